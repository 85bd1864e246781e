// node scripts/bench-worlds.mjs: builds the site, then measures Level 5's figures on headless
// llvmpipe (scripts/bench/worlds.ts, bundled for Node on the fly) and writes bench/WORLDS.md (npm run bench writes it too).
import { build } from 'esbuild';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { buildSite } from './build.mjs';
import { shaderPlugin } from './shader-plugin.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
await buildSite({ quiet: true });
const outfile = join(root, '.build/bench/worlds-main.mjs');
await build({
    entryPoints: [join(root, 'scripts/bench/worlds-main.ts')], outfile, bundle: true, platform: 'node', format: 'esm', target: 'node20',
    packages: 'external', plugins: [shaderPlugin(root)], logLevel: 'error',
});
process.env.SIGNED_DISTANCE_ROOT = root; // where the test helpers look for dist/
const { runWorldsBench } = await import(pathToFileURL(outfile).href);
await runWorldsBench(root);
