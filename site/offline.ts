// Registers the service worker that keeps the whole course for reading offline (see
// site/service-worker.js), and on the landing page says so in one quiet line once it holds.

/** The worker sits at the site's root, one folder above this script, whatever sub-path the site is served from. */
const WORKER_URL = new URL('../sw.js', import.meta.url);

export function keepCourseOffline(): void {
    // Service workers need a secure context (https or localhost); elsewhere the site is online only.
    if (!('serviceWorker' in navigator)) return;
    const status = document.querySelector<HTMLElement>('[data-offline-status]');
    navigator.serviceWorker.register(WORKER_URL).then(
        () => navigator.serviceWorker.ready,
        // A host that refuses the worker leaves the course working online; the line stays hidden.
        () => null,
    ).then((ready) => {
        if (!ready || !status) return;
        status.textContent = 'Saved on this device: every level now opens without a network.';
        status.hidden = false;
    });
}
