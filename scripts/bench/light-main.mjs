// node scripts/bench/light-main.mjs: only the light section of the benchmark, written to
// bench/LIGHT.md (npm run bench's report takes the same section from scripts/bench/light.ts).
import { build } from 'esbuild';
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { shaderPlugin } from '../shader-plugin.mjs';
import { serve } from '../static-server.mjs';
import { bundleTestPages } from '../test-pages.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const pages = await serve(await bundleTestPages(root));
const outfile = join(root, '.build/bench/light.mjs');
await build({
    stdin: { contents: "export * from './scripts/bench/light.ts'; export { launch } from './tests/helpers/browser.ts';", resolveDir: root, loader: 'ts' },
    outfile, bundle: true, platform: 'node', format: 'esm', target: 'node20', packages: 'external', plugins: [shaderPlugin(root)], logLevel: 'error',
});
const { measureLight, lightSection, launch } = await import(pathToFileURL(outfile).href);
const browser = await launch('llvmpipe');
const started = Date.now();
try {
    const page = await browser.newPage();
    await page.goto(pages.url + 'light-bench.html');
    const renderer = await page.evaluate(() => window.renderer());
    if (!/llvmpipe/.test(renderer)) throw new Error(`the benchmark runs on llvmpipe, not on ${renderer}`);
    await page.close();
    const results = await measureLight(browser, pages.url, (line) => console.log(`${((Date.now() - started) / 1000).toFixed(0).padStart(4)} s ${line}`));
    writeFileSync(join(root, 'bench/LIGHT.md'), lightSection(results, renderer));
    console.log('wrote bench/LIGHT.md');
} finally {
    await browser.close();
    await pages.close();
}
