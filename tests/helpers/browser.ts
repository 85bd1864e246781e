// Launches Debian's Chromium on one of the two software WebGL2 back ends and serves dist/, with
// every console message, page error and foreign request collected for the test to assert on.
import { type Browser, type Page, chromium } from 'playwright-core';
import { join } from 'node:path';
import { ROOT } from './root.ts';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { serve } from '../../scripts/static-server.mjs';

export type Backend = 'llvmpipe' | 'swiftshader';

const COMMON_FLAGS = [
    '--no-sandbox', '--headless', '--no-first-run', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--force-device-scale-factor=1', '--force-color-profile=srgb', '--hide-scrollbars',
];

export const BACKENDS: Record<Backend, { flags: string[]; renderer: RegExp }> = {
    llvmpipe: { flags: ['--use-gl=angle', '--use-angle=gl-egl', '--ignore-gpu-blocklist'], renderer: /llvmpipe/ },
    swiftshader: { flags: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'], renderer: /SwiftShader/ },
};

// Re-exported for the tests that still take it from here; new code imports ./root.ts.
export { ROOT };

export async function launch(backend: Backend | 'no-webgl', extraFlags: string[] = []): Promise<Browser> {
    const flags = backend === 'no-webgl' ? ['--disable-webgl', '--disable-3d-apis'] : BACKENDS[backend].flags;
    return chromium.launch({ executablePath: '/usr/bin/chromium', args: [...COMMON_FLAGS, ...flags, ...extraFlags] });
}

export type Site = { url: string; close(): Promise<void> };

export function serveSite(): Promise<Site> {
    return serve(join(ROOT, 'dist'));
}

/** What a page said and asked for that a clean page never does. */
export type PageProblems = { console: string[]; foreignRequests: string[] };

export async function openPage(browser: Browser, url: string, viewport = { width: 1100, height: 900 }): Promise<{ page: Page; problems: PageProblems }> {
    const page = await browser.newPage({ viewport });
    const problems = watchPage(page, url);
    await page.goto(url);
    return { page, problems };
}

/** Collects what `page` says and asks for from now on, foreign meaning outside `url`'s origin. */
export function watchPage(page: Page, url: string): PageProblems {
    const problems: PageProblems = { console: [], foreignRequests: [] };
    const origin = new URL(url).origin;
    page.on('console', (message) => {
        if (message.type() === 'error' || message.type() === 'warning') problems.console.push(`${message.type()}: ${message.text()}`);
    });
    page.on('pageerror', (error) => problems.console.push(`pageerror: ${error.message}`));
    page.on('request', (request) => {
        const requested = new URL(request.url());
        if (!['data:', 'blob:'].includes(requested.protocol) && requested.origin !== origin) problems.foreignRequests.push(request.url());
    });
    return problems;
}

/** The renderer string of the page's WebGL2, so a test fails when the back end is not the one asked for. */
export async function rendererOf(page: Page): Promise<string> {
    return page.evaluate(() => {
        const gl = document.createElement('canvas').getContext('webgl2');
        if (!gl) return 'no WebGL2';
        const info = gl.getExtension('WEBGL_debug_renderer_info');
        return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    });
}

/** Waits until every figure's widget is built, then scrolls each into view and waits until none is still loading. */
export async function waitForWidgets(page: Page): Promise<void> {
    await waitForMounting(page);
    for (let index = 0; index < (await page.locator('figure[data-widget]').count()); index++) await waitForFigure(page, index);
}

/**
 * Waits until every figure's widget is built (each read the permalink and joined what it shares in
 * its constructor), then until one figure (the index-th, or the first of a widget's name), scrolled
 * into view, is no longer loading. The others get no context: for a test that looks at one widget only.
 */
export async function waitForWidget(page: Page, which: number | string): Promise<void> {
    await waitForMounting(page);
    const index = typeof which === 'number' ? which : await page.locator('figure[data-widget]').evaluateAll((figures, name) => figures.findIndex((f) => (f as HTMLElement).dataset.widget === name), which);
    if (index < 0) throw new Error(`no figure of ${which} on the page`);
    await waitForFigure(page, index);
}

async function waitForMounting(page: Page): Promise<void> {
    await page.waitForFunction(() => [...document.querySelectorAll<HTMLElement>('figure[data-widget]')]
        .every((figure) => window.signedDistance?.widgets.has(figure) || figure.dataset.state === 'error'), undefined, { timeout: 20_000 });
}

async function waitForFigure(page: Page, index: number): Promise<void> {
    const figure = page.locator('figure[data-widget]').nth(index);
    await figure.scrollIntoViewIfNeeded();
    await page.waitForFunction((node) => node?.getAttribute('data-state') !== 'loading', await figure.elementHandle(), { timeout: 20_000 });
}

/** Resolves after the page's next animation frame: a widget shows the reader's last change (readouts, knob labels) in the frame it draws. */
export async function nextFrame(page: Page): Promise<void> {
    await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => resolve())));
}

/** Loads `url` afresh in `page`, even where it differs from the page's address only in its hash (a widget reads its permalink only at load). */
export async function reopen(page: Page, url: string): Promise<void> {
    await page.goto('about:blank');
    await page.goto(url);
}

export type BrowserSite = { browser: Browser; site: Site };

/** A browser on `backend` (or with WebGL switched off) and the built site served beside it. */
export async function openSite(backend: Backend | 'no-webgl'): Promise<BrowserSite> {
    const [browser, site] = await Promise.all([launch(backend), serveSite()]);
    return { browser, site };
}

export type WidgetPage = BrowserSite & { page: Page; problems: PageProblems };

/** A browser on `backend` at a page of the site, its renderer checked and every widget ready. */
export async function openWidgetPage(backend: Backend, path: string): Promise<WidgetPage> {
    const { browser, site } = await openSite(backend);
    const { page, problems } = await openPage(browser, site.url + path);
    const renderer = await rendererOf(page);
    if (!BACKENDS[backend].renderer.test(renderer)) throw new Error(`asked for ${backend}, got ${renderer}`);
    await waitForWidgets(page);
    return { browser, site, page, problems };
}

export async function closeSite(session: Partial<BrowserSite>): Promise<void> {
    await session.browser?.close();
    await session.site?.close();
}
