// npm run bench: builds the site and the test pages, then runs scripts/bench/run.ts (bundled for
// Node on the fly), which measures on headless llvmpipe and writes bench/REPORT.md with its SVG,
// then every companion file (bench/LIGHT.md, NORMALS.md, WORLDS.md, GLYPH.md, STL.md).
import { build } from 'esbuild';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { buildSite } from './build.mjs';
import { shaderPlugin } from './shader-plugin.mjs';
import { serve } from './static-server.mjs';
import { bundleTestPages } from './test-pages.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const startedAt = Date.now();
const { dist } = await buildSite({ quiet: true });
const pagesDir = await bundleTestPages(root);
// Inside the project, so the bundle's external packages resolve from its node_modules.
const outfile = join(root, '.build/bench/run.mjs');
await build({
    entryPoints: [join(root, 'scripts/bench/run.ts')], outfile, bundle: true, platform: 'node', format: 'esm', target: 'node20',
    packages: 'external', plugins: [shaderPlugin(root)], logLevel: 'error',
});
const built = (Date.now() - startedAt) / 1000; // the site, the test pages and this bundle
const [site, pages] = await Promise.all([serve(dist, 0, { isolated: true }), serve(pagesDir)]);
process.env.SIGNED_DISTANCE_ROOT = root; // where the test helpers look for dist/
try {
    const { runBench } = await import(pathToFileURL(outfile).href);
    await runBench(root, site, pages, startedAt, built);
} finally {
    await Promise.all([site.close(), pages.close()]);
}
