// Builds the static site into dist/: pages framed from the site map (site/levels.json) with their
// TeX typeset as MathML, one bundled script (each widget a chunk of its own), styles and images.
// Every URL is relative.
import { build } from 'esbuild';
import { cpSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { shaderPlugin } from './shader-plugin.mjs';
import { framePage, readSiteMap, sitePages } from './site-frame.mjs';
import { typesetMath } from './typeset.mjs';
import { writeServiceWorker } from './offline.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const dist = join(root, 'dist');

export async function buildSite({ quiet = false } = {}) {
    rmSync(dist, { recursive: true, force: true });
    mkdirSync(join(dist, 'levels'), { recursive: true });

    await build({
        entryPoints: [join(root, 'site/main.ts')],
        outdir: join(dist, 'assets'),
        bundle: true,
        splitting: true,
        format: 'esm',
        target: 'es2022',
        minify: true,
        sourcemap: 'linked',
        chunkNames: 'chunks/[name]-[hash]',
        plugins: [shaderPlugin(root)],
        logLevel: quiet ? 'error' : 'warning',
    });
    // The playground's STL worker, a module script of its own beside the bundle (assets/stl-worker.js).
    await build({
        entryPoints: [join(root, 'lib/playground/stl-worker.ts')],
        outfile: join(dist, 'assets/stl-worker.js'),
        bundle: true,
        format: 'esm',
        target: 'es2022',
        minify: true,
        logLevel: quiet ? 'error' : 'warning',
    });

    const levels = readSiteMap(root);
    const pages = sitePages(levels);
    const unlisted = readdirSync(join(root, 'levels')).map((f) => `levels/${f}`).filter((page) => !pages.includes(page));
    if (unlisted.length) throw new Error(`${unlisted.join(', ')}: not a written level of site/levels.json`);
    for (const page of pages) {
        const html = framePage(readFileSync(join(root, page), 'utf8'), page, levels);
        writeFileSync(join(dist, page), typesetMath(html, page));
    }
    // One stylesheet: the site's look first, then each part's own file in name order.
    const sheets = readdirSync(join(root, 'styles')).filter((f) => f.endsWith('.css')).sort((a, b) => (a === 'site.css' ? -1 : b === 'site.css' ? 1 : a.localeCompare(b)));
    mkdirSync(join(dist, 'styles'));
    writeFileSync(join(dist, 'styles/site.css'), sheets.map((f) => `/* styles/${f} */\n${readFileSync(join(root, 'styles', f), 'utf8')}`).join('\n'));
    cpSync(join(root, 'images'), join(dist, 'images'), { recursive: true });
    await writeServiceWorker(dist);
    if (!quiet) console.log(`built ${pages.length} pages into dist/`);
    return { dist, pages };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
    await buildSite();
}
