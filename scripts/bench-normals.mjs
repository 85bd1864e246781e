// The normals benchmark alone: bundles the test pages and scripts/bench/normals.ts, then measures on
// headless llvmpipe and writes bench/NORMALS.md and bench/normals.svg (npm run bench writes them too).
import { build } from 'esbuild';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { shaderPlugin } from './shader-plugin.mjs';
import { serve } from './static-server.mjs';
import { bundleTestPages } from './test-pages.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const pagesDir = await bundleTestPages(root);
const outfile = join(root, '.build/bench/normals.mjs');
await build({
    entryPoints: [join(root, 'scripts/bench/normals.ts')], outfile, bundle: true, platform: 'node', format: 'esm', target: 'node20',
    packages: 'external', plugins: [shaderPlugin(root)], logLevel: 'error',
});
const pages = await serve(pagesDir);
try {
    const { runNormalsBench } = await import(pathToFileURL(outfile).href);
    await runNormalsBench(root, pages.url);
} finally {
    await pages.close();
}
