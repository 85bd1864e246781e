// Bundles the test pages (tests/pages/*.html with their .ts entries) into a folder of their own,
// never into dist/: the numerics suite and the benchmark serve that folder.
import { build } from 'esbuild';
import { copyFileSync, mkdtempSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { shaderPlugin } from './shader-plugin.mjs';

/** Bundles every tests/pages entry into a fresh temporary folder and returns its path. */
export async function bundleTestPages(root) {
    const pages = join(root, 'tests/pages');
    const out = mkdtempSync(join(tmpdir(), 'signed-distance-pages-'));
    const entries = readdirSync(pages).filter((f) => f.endsWith('.ts')).map((f) => join(pages, f));
    await build({ entryPoints: entries, outdir: out, bundle: true, format: 'esm', target: 'es2022', plugins: [shaderPlugin(root)], logLevel: 'error' });
    for (const file of readdirSync(pages).filter((f) => f.endsWith('.html'))) copyFileSync(join(pages, file), join(out, file));
    return out;
}
