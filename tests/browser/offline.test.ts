// Offline reading: one visit to the landing page keeps the whole course. With the network off and
// the server answering nothing, every other page opens from the service worker's cache and every
// widget draws; a rebuild with changed content gets a new worker whose cache replaces the old one.
// The site is served from a copy of dist/ behind a symlink, so the rebuild swaps the folder under
// the same origin and port and never touches the dist/ other tests read.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, renameSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { pathToFileURL } from 'node:url';
import { ROOT, type Site, launch, waitForWidgets } from '../helpers/browser.ts';
import { DIST, PAGES } from '../helpers/pages.ts';
import { snapshotColours } from '../helpers/pictures.ts';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { serve } from '../../scripts/static-server.mjs';

const REBUILT_PAGE = 'levels/1-distance.html';
const REBUILT_SENTENCE = 'This sentence exists only in the rebuilt copy.';

describe('offline reading', () => {
    const folder = mkdtempSync(join(tmpdir(), 'signed-distance-offline-'));
    const live = join(folder, 'live');
    let browser: Browser;
    let context: BrowserContext;
    let site: Site;
    const problems: string[] = [];

    /** Points the served folder at `name` under the temporary folder, atomically. */
    function serveFolder(name: string): void {
        symlinkSync(join(folder, name), `${live}.next`);
        renameSync(`${live}.next`, live);
    }

    async function open(path: string): Promise<Page> {
        const page = await context.newPage();
        page.on('console', (message) => ['error', 'warning'].includes(message.type()) && problems.push(`${path}: ${message.text()}`));
        page.on('pageerror', (error) => problems.push(`${path}: ${error.message}`));
        await page.goto(site.url + path);
        return page;
    }

    before(async () => {
        cpSync(DIST, join(folder, 'first'), { recursive: true });
        mkdirSync(join(folder, 'nothing'));
        serveFolder('first');
        [browser, site] = await Promise.all([launch('llvmpipe'), serve(live)]);
        context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
    });
    after(async () => {
        await browser?.close();
        await site?.close();
        rmSync(folder, { recursive: true, force: true });
    });

    test('after one visit every page opens and draws with the network off', async () => {
        const landing = await open('index.html');
        await landing.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 30_000 });
        const status = landing.locator('[data-offline-status]');
        await status.waitFor({ state: 'visible' });
        assert.match(await status.textContent() ?? '', /without a network/);
        const cached = await landing.evaluate(async () => {
            const [key] = await caches.keys();
            return (await (await caches.open(key)).keys()).map((request) => new URL(request.url).pathname);
        });
        assert.ok(cached.some((path) => path.endsWith('/main.js')), `cached: ${cached.length} files, no main.js`);
        assert.deepEqual(cached.filter((path) => path.endsWith('.map')), [], 'source maps kept offline');

        serveFolder('nothing');
        await context.setOffline(true);
        const notFromCache: string[] = [];
        context.on('response', (response) => !response.fromServiceWorker() && notFromCache.push(response.url()));
        context.on('requestfailed', (request) => notFromCache.push(`failed: ${request.url()}`));
        for (const path of PAGES.filter((path) => path !== 'index.html')) {
            const page = await open(path);
            assert.match(await page.locator('h1').textContent() ?? '', /\S/, `${path}: no heading`);
            await waitForWidgets(page);
            for (const { name, state, colours } of await snapshotColours(page)) {
                assert.equal(state, 'ready', `${path}: ${name}`);
                // A blank picture is one colour; the renderer's first stage, a silhouette, is rightly two.
                assert.ok(colours > 1, `${path}: ${name} drew a blank picture (${colours} colours)`);
            }
            await page.close();
        }
        assert.deepEqual(notFromCache, [], 'requests that the cache did not answer');
        assert.deepEqual(problems, []);
        await landing.close();
        await context.setOffline(false);
    });

    test('a rebuild with changed content replaces the cache whole and is what is served', async () => {
        const rebuilt = join(folder, 'second');
        cpSync(join(folder, 'first'), rebuilt, { recursive: true });
        const html = readFileSync(join(rebuilt, REBUILT_PAGE), 'utf8');
        writeFileSync(join(rebuilt, REBUILT_PAGE), html.replace('<p class="lede">', `<p class="lede">${REBUILT_SENTENCE} `));
        // The build's own module, loaded from where it lives so that it finds its worker template.
        const { writeServiceWorker } = await import(pathToFileURL(join(ROOT, 'scripts/offline.mjs')).href);
        const { version } = await writeServiceWorker(rebuilt);
        serveFolder('second');

        // Cache-first: the visit that finds the new worker is still the old build, whole.
        const page = await open(REBUILT_PAGE);
        assert.doesNotMatch(await page.locator('.lede').textContent() ?? '', new RegExp(REBUILT_SENTENCE));
        // The browser looks for a new worker after each navigation; it installs, then the old cache goes.
        const kept = await page.evaluate(async (version) => {
            for (let tries = 0; tries < 300; tries++) {
                const keys = await caches.keys();
                if (keys.length === 1 && keys[0].endsWith(` ${version}`)) return keys;
                await new Promise((wait) => setTimeout(wait, 100));
            }
            return caches.keys();
        }, version);
        assert.equal(kept.length, 1, `caches: ${kept.join(', ')}`);
        assert.ok(kept[0].endsWith(` ${version}`), `caches: ${kept.join(', ')}, wanted ${version}`);
        await page.reload();
        assert.match(await page.locator('.lede').textContent() ?? '', new RegExp(REBUILT_SENTENCE));

        // And the new build is the one kept for offline reading.
        serveFolder('nothing');
        await context.setOffline(true);
        await page.reload();
        assert.match(await page.locator('.lede').textContent() ?? '', new RegExp(REBUILT_SENTENCE));
        await waitForWidgets(page);
        for (const { name, state } of await snapshotColours(page)) assert.equal(state, 'ready', name);
        assert.deepEqual(problems, []);
        await context.setOffline(false);
    });
});
