// What a reader can do to a page: slam every slider to its ends and hold a key down, share a
// permalink, paste garbage into the URL, and save a widget's picture as a PNG.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { type PageProblems, openPage, reopen, waitForWidget, waitForWidgets, watchPage } from '../helpers/browser.ts';
import { describeWithSite } from '../helpers/suite.ts';
import { PAGES, widgetsOn } from '../helpers/pages.ts';
import { type Schema, defaultState } from '../../lib/state.ts';

const BROKEN = /NaN|Infinity|undefined|null/;
// A saved still is drawn at full resolution where the screen may show a half-resolution frame, so
// edges differ; a missing layer (an overlay canvas, the labels) differs over far more of it.
const MOST_DIFFERING = 0.04;

/** The share of `seen`'s pixels whose colour in `saved` (sampled at the same place) is off by more than a quarter in some channel. */
function differingShare(saved: PNG, seen: PNG): number {
    let differing = 0;
    for (let y = 0; y < seen.height; y++) {
        for (let x = 0; x < seen.width; x++) {
            const i = 4 * (y * seen.width + x);
            const j = 4 * (Math.floor(((y + 0.5) * saved.height) / seen.height) * saved.width + Math.floor(((x + 0.5) * saved.width) / seen.width));
            if ([0, 1, 2].some((c) => Math.abs(saved.data[j + c] - seen.data[i + c]) > 64)) differing++;
        }
    }
    return differing / (seen.width * seen.height);
}
const widgetPages = PAGES.filter((p) => widgetsOn(p).length > 0);

describeWithSite('reader input on llvmpipe', 'llvmpipe', (session) => {
    for (const path of widgetPages) {
        describe(path, () => {
            // One page for the tests that read it as they find it, in an order where each leaves what
            // the next needs: Save PNG, then the permalinks (a knob moved one step from its end), then
            // every slider slammed to its ends. The hero holds still, so the screen and the saved
            // picture show the same moment.
            let page: Page;
            let problems: PageProblems;
            before(async () => {
                page = await session.browser.newPage({ viewport: { width: 1100, height: 900 }, reducedMotion: 'reduce' });
                problems = watchPage(page, session.site.url);
                await page.goto(session.site.url + path);
                await waitForWidgets(page);
            });
            after(() => page.close());

            test(`${path}: every widget's picture is saved as a PNG with every layer the reader sees`, async () => {
                for (const [index, name] of widgetsOn(path).entries()) {
                    const figure = page.locator('figure[data-widget]').nth(index);
                    // The pictures, not the whole figure, which may be taller than the window.
                    await figure.locator('.stage').scrollIntoViewIfNeeded();
                    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
                    // The picture and any canvas beside it (the look-at camera's outside view), in CSS pixels of the viewport.
                    const frame = await figure.locator('.stage canvas').evaluateAll((canvases: HTMLCanvasElement[]) => {
                        const boxes = canvases.filter((c) => c.clientWidth > 0 && c.checkVisibility()).map((c) => c.getBoundingClientRect());
                        const [x, y] = [Math.min(...boxes.map((b) => b.left)), Math.min(...boxes.map((b) => b.top))];
                        return { x, y, width: Math.max(...boxes.map((b) => b.right)) - x, height: Math.max(...boxes.map((b) => b.bottom)) - y };
                    });
                    const seen = PNG.sync.read(await page.screenshot({ clip: frame, animations: 'disabled' }));
                    const [download] = await Promise.all([page.waitForEvent('download'), figure.getByRole('button', { name: 'Save PNG' }).click()]);
                    assert.equal(download.suggestedFilename(), `${name}.png`);
                    const png = PNG.sync.read(readFileSync((await download.path())!));
                    // A saved picture is a still at full resolution, the canvas's CSS size × devicePixelRatio, spanning the frame.
                    const full = await figure.locator('canvas.stage-canvas').evaluate((c: HTMLCanvasElement, { width, height }) => {
                        const box = c.getBoundingClientRect();
                        const [x, y] = [Math.round(c.clientWidth * devicePixelRatio) / box.width, Math.round(c.clientHeight * devicePixelRatio) / box.height];
                        return [Math.max(1, Math.round(width * x)), Math.max(1, Math.round(height * y))];
                    }, frame);
                    assert.deepEqual([png.width, png.height], full);
                    // It shows what the screen shows there: the picture and every layer on it or beside it.
                    const differing = differingShare(png, seen);
                    assert.ok(differing < MOST_DIFFERING, `${name}: ${(100 * differing).toFixed(1)}% of the saved picture differs from the screen`);
                }
            });

            test(`${path}: each widget's state round-trips through its permalink`, async () => {
                // One more page opens each link in turn, afresh: a widget reads its permalink only at load.
                const shared = await session.browser.newPage({ viewport: { width: 1100, height: 900 } });
                for (const [index, name] of widgetsOn(path).entries()) {
                    const figure = page.locator('figure[data-widget]').nth(index);
                    const slider = figure.locator('input[type="range"]').first();
                    if (await slider.count()) {
                        await slider.focus();
                        await page.keyboard.press('End');
                        await page.keyboard.press('ArrowLeft');
                    }
                    await figure.getByRole('button', { name: 'Copy link' }).click();
                    const url = page.url();
                    assert.match(url, new RegExp(`#${name}`));
                    // A permalink addresses only the first figure of its kind on the page.
                    if (widgetsOn(path).indexOf(name) !== index) continue;
                    const state = await figure.evaluate((f) => JSON.stringify(window.signedDistance.widgets.get(f as HTMLElement)!.state));
                    await reopen(shared, url);
                    await waitForWidget(shared, index);
                    const reopened = await shared.locator('figure[data-widget]').nth(index).evaluate((f) => JSON.stringify(window.signedDistance.widgets.get(f as HTMLElement)!.state));
                    assert.equal(reopened, state, `${name}: permalink lost the state`);
                }
                await shared.close();
            });

            test(`${path}: Home, End and a held key on every slider give finite readouts`, async () => {
                const sliders = page.locator('figure[data-widget] input[type="range"]');
                for (let i = 0; i < (await sliders.count()); i++) {
                    const slider = sliders.nth(i);
                    await slider.focus();
                    await page.keyboard.press('End');
                    await page.keyboard.press('Home');
                    for (let k = 0; k < 20; k++) await page.keyboard.press('ArrowRight', { delay: 0 });
                    await page.keyboard.press('End');
                }
                await page.waitForTimeout(200);
                const shown = await page.locator('figure[data-widget] .knobs, figure[data-widget] output, figure[data-widget] [aria-live]').allTextContents();
                assert.deepEqual(shown.filter((text) => BROKEN.test(text)), []);
                const states = await page.locator('figure[data-widget]').evaluateAll((fs) => fs.map((f) => (f as HTMLElement).dataset.state));
                assert.deepEqual(states.filter((s) => s !== 'ready'), []);
                assert.deepEqual(problems.console, []);
            });
        });

        test(`${path}: garbage, NaN, huge numbers and markup in the URL fall back to defaults`, async () => {
            const [first] = widgetsOn(path);
            // One page, loaded afresh with each hostile hash; only the first widget is addressed by them.
            // What each schema field makes of such values is tests/unit/widget-permalinks.test.ts's.
            const hashes = [`${first}?%%%`, `${first}?sliceZ=NaN&steps=1e999&x=<img src=x onerror=alert(1)>&${'a=1&'.repeat(500)}`, '%E0%A4%A'];
            const { page, problems } = await openPage(session.browser, `${session.site.url}${path}#${hashes[0]}`);
            for (const hash of hashes) {
                if (hash !== hashes[0]) await reopen(page, `${session.site.url}${path}#${hash}`);
                await waitForWidget(page, 0);
                // The schema crosses to Node as data (its formatting functions left behind), for defaultState there.
                const [state, schema] = await page.locator('figure[data-widget]').first().evaluate((f) => {
                    const widget = window.signedDistance.widgets.get(f as HTMLElement)!;
                    return [widget.state as Record<string, unknown>, JSON.parse(JSON.stringify(widget.schema)) as Schema];
                });
                const defaults = defaultState(schema);
                for (const value of Object.values(state)) assert.ok(typeof value !== 'number' || Number.isFinite(value), `${hash}: ${JSON.stringify(state)}`);
                if (!hash.includes('=NaN')) assert.equal(JSON.stringify(state), JSON.stringify(defaults), hash);
                assert.equal(await page.locator('img[src="x"]').count(), 0);
                assert.deepEqual(problems.console, [], hash);
            }
            await page.close();
        });
    }
});
