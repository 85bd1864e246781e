// The STL export in Chromium: a large grid goes to the worker (bundled as its own module script,
// under the page's CSP) and comes back as the same file of the same size the main thread writes; a small one stays.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import type { PageProblems } from '../helpers/browser.ts';
import { type TestPage, openTestPage } from '../helpers/test-pages.ts';

let opened: TestPage;
let page: Page;
let problems: PageProblems;
before(async () => {
    opened = await openTestPage('stl.html');
    ({ page, problems } = opened);
    await page.waitForFunction(() => window.sphereStl !== undefined);
});
after(() => opened?.close());

test('a 72³ grid is meshed in the worker into the same STL the main thread writes', async () => {
    const inWorker = await page.evaluate(() => window.sphereStl(72, true));
    const inPlace = await page.evaluate(() => window.sphereStl(72, false));
    assert.equal(inWorker.workers, 1);
    assert.equal(inWorker.detached, true);
    assert.equal(inPlace.workers, 0);
    assert.ok(inWorker.length > 84 + 50 * 10_000, `${inWorker.length} bytes`);
    assert.equal(inWorker.length, inPlace.length);
    assert.deepEqual(inWorker.bytes, inPlace.bytes);
    assert.deepEqual(inWorker.size, inPlace.size);
    assert.ok(Math.abs(Math.max(...inWorker.size) - 50) < 1e-3, `${inWorker.size}`);
});

test('a small grid is meshed in place even when a worker is offered', async () => {
    const small = await page.evaluate(() => window.sphereStl(32, true));
    assert.equal(small.workers, 0);
    assert.equal(small.detached, false);
});

test('no console errors or foreign requests', () => {
    assert.deepEqual(problems, { console: [], foreignRequests: [] });
});
