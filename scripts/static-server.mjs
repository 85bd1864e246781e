// A static file server for dist/: what npm start runs and what the browser tests load pages from.
import { createServer } from 'node:http';
import { createReadStream, statSync } from 'node:fs';
import { extname, join, normalize, sep } from 'node:path';

const TYPES = {
    '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
    '.map': 'application/json', '.json': 'application/json', '.svg': 'image/svg+xml', '.png': 'image/png', '.ico': 'image/x-icon',
};

/**
 * Starts a static server for `dir`; port 0 picks a free one. Resolves to { url, close }. `isolated`
 * makes its pages cross-origin isolated (the benchmark's: there performance.now() counts in 5 µs, not 100 µs).
 */
export function serve(dir, port = 0, { isolated = false } = {}) {
    const isolation = isolated ? { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' } : {};
    const server = createServer((request, response) => {
        const path = decodeURIComponent(new URL(request.url ?? '/', 'http://localhost').pathname);
        let file = normalize(join(dir, path));
        if (!file.startsWith(normalize(dir) + sep) && file !== normalize(dir)) return notFound(response);
        try {
            if (statSync(file).isDirectory()) file = join(file, 'index.html');
            statSync(file);
        } catch {
            return notFound(response);
        }
        response.writeHead(200, { 'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream', 'Cache-Control': 'no-cache', ...isolation });
        createReadStream(file).pipe(response);
    });
    return new Promise((resolve, reject) => {
        server.once('error', reject);
        server.listen(port, '127.0.0.1', () => {
            const { port: bound } = server.address();
            resolve({ url: `http://localhost:${bound}/`, close: () => new Promise((done) => server.close(done)) });
        });
    });
}

function notFound(response) {
    response.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' });
    response.end('not found\n');
}
