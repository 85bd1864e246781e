// The generative figure on both back ends: its field against the twin, goldens, knobs that change
// the picture, and Save PNG producing a PNG of exactly the picture on screen.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import type { Browser, Page } from 'playwright-core';
import { BACKENDS, type Backend, type Site, waitForWidgets, closeSite, openWidgetPage } from '../helpers/browser.ts';
import { TOLERANCE, checkGolden, compareImages } from '../helpers/images.ts';
import { renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, twinImage, widgetState } from '../helpers/plane.ts';
import { ART, type ArtState, artField, artStillColor } from '../../lib/scenes/generative-art.ts';
import { planePoint } from '../../lib/plane.ts';

const WIDGET = 'generative-art';
const DEFAULT: ArtState = { period: 0.6, blend: 0.25, warp: 0.15, rings: 12, hue: 0.6 };

for (const backend of Object.keys(BACKENDS) as Backend[]) {
    describe(`generative art on ${backend}`, () => {
        let browser: Browser, site: Site, page: Page;
        before(async () => ({ browser, site, page } = await openWidgetPage(backend, 'levels/2-algebra.html')));
        after(() => closeSite({ browser, site }));

        for (const state of [DEFAULT, { period: 0.9, blend: 0.6, warp: 0.35, rings: 14, hue: 0.1 }]) {
            test(`the field matches the float64 twin at pixel centres (cell ${state.period}, k ${state.blend}, wave ${state.warp})`, async () => {
                await setWidgetState(page, WIDGET, state);
                // Cell borders of the repetition are where float32 and float64 may pick different cells.
                const report = await compareChannel(page, WIDGET, 160, 80, 0, (c, res) => artField(planePoint(c, res, ART.halfHeight), state), 0.1);
                assert.ok(report.compared > 0.8 * 160 * 80, JSON.stringify(report));
                assert.ok(report.worst < (backend === 'swiftshader' ? 1e-4 : 5e-6), JSON.stringify(report));
            });
        }

        for (const [name, state] of [['default', DEFAULT], ['dense', { period: 0.4, blend: 0.1, warp: 0.3, rings: 14, hue: 0.85 }]] as const) {
            test(`matches its golden image: ${name}`, async () => {
                await setWidgetState(page, WIDGET, state);
                const image = await renderWidget(page, WIDGET, 320, 160);
                const result = checkGolden(`${WIDGET}-${name}`, image, TOLERANCE[backend], { canUpdate: backend === 'llvmpipe' });
                assert.ok(result.ok, result.message);
            });
        }

        test('the picture matches its float64 twin (the still shown without WebGL2)', async () => {
            await setWidgetState(page, WIDGET, DEFAULT);
            const gpu = await renderWidget(page, WIDGET, 200, 100);
            const result = compareImages(gpu, twinImage(200, 100, (c, res) => artStillColor(c, res, DEFAULT)), { channel: 3, outlierShare: 0.01 });
            assert.ok(result.ok, result.message);
        });

        test('each knob is a slider that changes the picture', async () => {
            await page.reload();
            await waitForWidgets(page);
            const before = await renderWidget(page, WIDGET, 160, 80);
            for (const description of ['size of the repeated cell', 'blend radius of the smooth union', 'amplitude of the wave', 'contour bands per unit of distance', 'where the palette starts']) {
                const slider = page.locator(`[data-widget="${WIDGET}"]`).getByLabel(description);
                await slider.focus();
                await page.keyboard.press('PageUp');
                const after = await renderWidget(page, WIDGET, 160, 80);
                assert.ok(compareImages(after, before, { channel: 8, outlierShare: 0.02 }).ok === false, `${description} did not change the picture`);
                await page.keyboard.press('PageDown');
            }
            assert.deepEqual(await widgetState(page, WIDGET), DEFAULT);
        });

        test('Save PNG downloads a PNG of the picture as drawn, at the canvas size', async () => {
            await setWidgetState(page, WIDGET, { period: 0.7, hue: 0.3 });
            const figure = page.locator(`[data-widget="${WIDGET}"]`);
            const [download] = await Promise.all([page.waitForEvent('download'), figure.getByRole('button', { name: 'Save PNG' }).click()]);
            assert.equal(download.suggestedFilename(), `${WIDGET}.png`);
            const file = readFileSync((await download.path())!);
            assert.deepEqual([...file.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'not a PNG signature');
            const png = PNG.sync.read(file);
            const size = await figure.locator('canvas').evaluate((canvas: HTMLCanvasElement) => [canvas.width, canvas.height]);
            assert.deepEqual([png.width, png.height], size);
            const drawn = await renderWidget(page, WIDGET, png.width, png.height);
            const comparison = compareImages({ width: png.width, height: png.height, data: new Uint8Array(png.data) }, drawn, TOLERANCE[backend]);
            assert.ok(comparison.ok, comparison.message);
        });
    });
}
