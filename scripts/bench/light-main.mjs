// node scripts/bench/light-main.mjs: only the light measurements, written to bench/LIGHT.md
// (npm run bench writes it too, with scripts/bench/companions.ts).
import { build } from 'esbuild';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { shaderPlugin } from '../shader-plugin.mjs';
import { serve } from '../static-server.mjs';
import { bundleTestPages } from '../test-pages.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const pages = await serve(await bundleTestPages(root));
const outfile = join(root, '.build/bench/light.mjs');
await build({
    stdin: { contents: "export { writeLightReport } from './scripts/bench/companions.ts'; export { launch } from './tests/helpers/browser.ts';", resolveDir: root, loader: 'ts' },
    outfile, bundle: true, platform: 'node', format: 'esm', target: 'node20', packages: 'external', plugins: [shaderPlugin(root)], logLevel: 'error',
});
const { writeLightReport, launch } = await import(pathToFileURL(outfile).href);
const browser = await launch('llvmpipe');
const started = Date.now();
try {
    await writeLightReport(root, browser, pages.url, (line) => console.log(`${((Date.now() - started) / 1000).toFixed(0).padStart(4)} s ${line}`));
    console.log('wrote bench/LIGHT.md');
} finally {
    await browser.close();
    await pages.close();
}
