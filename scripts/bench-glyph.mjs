// node scripts/bench-glyph.mjs: runs scripts/bench/glyph.ts (bundled for Node on the fly) on the
// float64 twin and writes its section to bench/GLYPH.md (npm run bench writes it too). No browser is needed.
import { build } from 'esbuild';
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const outfile = join(root, '.build/bench/glyph.mjs');
await build({ entryPoints: [join(root, 'scripts/bench/glyph.ts')], outfile, bundle: true, platform: 'node', format: 'esm', target: 'node20', packages: 'external', logLevel: 'error' });
const { glyphSection, measureGlyphs } = await import(pathToFileURL(outfile).href);
writeFileSync(join(root, 'bench/GLYPH.md'), glyphSection(measureGlyphs()));
console.log('wrote bench/GLYPH.md');
