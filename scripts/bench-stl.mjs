// node scripts/bench-stl.mjs: runs scripts/bench/stl.ts (bundled for Node on the fly) and writes
// bench/STL.md. No browser is needed.
import { build } from 'esbuild';
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const outfile = join(root, '.build/bench/stl.mjs');
await build({ entryPoints: [join(root, 'scripts/bench/stl.ts')], outfile, bundle: true, platform: 'node', format: 'esm', target: 'node20', packages: 'external', logLevel: 'error' });
const { stlReport } = await import(pathToFileURL(outfile).href);
writeFileSync(join(root, 'bench/STL.md'), stlReport());
console.log('wrote bench/STL.md');
