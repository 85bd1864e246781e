// The course's service worker (built into dist/sw.js by scripts/offline.mjs, which replaces
// COURSE_BUILD with the build's file list and content hash). It keeps one whole build of the
// course in one cache, so every page, chunk, style and image opens with the network off.
//
// Why cache-first from one version's cache: every response a page gets (its HTML, main.js, each
// widget chunk, the stylesheet) comes from the same build, so a page can never mix an old
// main.js with new chunk names. A new build is a new worker: it caches every file before it
// takes over (addAll is all or nothing), then the old cache is deleted whole. A reader sees the
// new build from the first page opened after that swap; the page open during it stays as it was.
/* global COURSE_BUILD */
const { version, files } = COURSE_BUILD;
const scope = new URL('./', self.location.href);
const PREFIX = `signed-distance ${scope.pathname} `;
const CACHE = PREFIX + version;

self.addEventListener('install', (event) => {
    // 'reload' skips the HTTP cache, so the copy is this build's bytes and nothing older.
    const requests = files.map((file) => new Request(new URL(file, scope), { cache: 'reload' }));
    event.waitUntil(caches.open(CACHE).then((cache) => cache.addAll(requests)).then(() => self.skipWaiting()));
});

self.addEventListener('activate', (event) => {
    event.waitUntil(
        caches.keys()
            .then((keys) => Promise.all(keys.filter((key) => key.startsWith(PREFIX) && key !== CACHE).map((key) => caches.delete(key))))
            .then(() => self.clients.claim()),
    );
});

self.addEventListener('fetch', (event) => {
    const { request } = event;
    const url = new URL(request.url);
    if (request.method !== 'GET' || url.origin !== scope.origin || !url.pathname.startsWith(scope.pathname)) return;
    event.respondWith(fromCache(request, url));
});

/** The cached copy of this build; a file the build did not list (or a lost cache) goes to the network. */
async function fromCache(request, url) {
    const cache = await caches.open(CACHE);
    // A folder is its index page, as on the static server; a page's query is for the page, not the file.
    if (url.pathname.endsWith('/')) url.pathname += 'index.html';
    url.hash = '';
    const cached = await cache.match(url.href, { ignoreSearch: request.mode === 'navigate' });
    return cached ?? fetch(request);
}
