// The offline copy: after the rest of the build, lists every file in dist/, hashes their contents
// and writes dist/sw.js, the service worker (site/service-worker.js) with that list and version
// built in. Any change to any file gives a new version, and so a new worker and a fresh cache.
// Source maps stay on the server: only the developer tools ask for them, and they are over half
// the bytes of the build.
import { build } from 'esbuild';
import { createHash } from 'node:crypto';
import { readFileSync, readdirSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
export const WORKER_FILE = 'sw.js';

/** Every file under `dir`, as sorted relative URLs with forward slashes. */
function filesUnder(dir, top = dir) {
    return readdirSync(dir, { withFileTypes: true })
        .flatMap((entry) => (entry.isDirectory() ? filesUnder(join(dir, entry.name), top) : [relative(top, join(dir, entry.name)).split(sep).join('/')]))
        .sort();
}

/** Writes `dist`/sw.js for the files now in `dist`; returns the version and the cached file list. */
export async function writeServiceWorker(dist) {
    const files = filesUnder(dist).filter((file) => file !== WORKER_FILE && !file.endsWith('.map'));
    const hash = createHash('sha256');
    for (const file of files) hash.update(`${file}\0`).update(readFileSync(join(dist, file))).update('\0');
    const version = hash.digest('hex').slice(0, 16);
    await build({
        entryPoints: [join(root, 'site/service-worker.js')],
        outfile: join(dist, WORKER_FILE),
        bundle: true,
        format: 'iife',
        target: 'es2022',
        minify: true,
        define: { COURSE_BUILD: JSON.stringify({ version, files }) },
        logLevel: 'error',
    });
    return { version, files };
}
