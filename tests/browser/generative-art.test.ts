// The generative figure on both back ends: its field against the twin, goldens, knobs that change
// the picture, and Save PNG producing a PNG of exactly the picture on screen.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { waitForWidget } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { TOLERANCE, compareImages } from '../helpers/images.ts';
import { renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, twinImage, widgetState } from '../helpers/plane.ts';
import { ART, type ArtState, artField, artStillColor } from '../../lib/scenes/generative-art.ts';
import { planePoint } from '../../lib/plane.ts';

const WIDGET = 'generative-art';
const DEFAULT: ArtState = { period: 0.6, blend: 0.25, warp: 0.15, rings: 12, hue: 0.6 };

forEachBackend('generative art', 'levels/2-algebra.html', (session) => {
    for (const state of [DEFAULT, { period: 0.9, blend: 0.6, warp: 0.35, rings: 14, hue: 0.1 }]) {
        test(`the field matches the float64 twin at pixel centres (cell ${state.period}, k ${state.blend}, wave ${state.warp})`, async () => {
            await setWidgetState(session.page, WIDGET, state);
            // Cell borders of the repetition are where float32 and float64 may pick different cells.
            const report = await compareChannel(session.page, WIDGET, 160, 80, 0, (c, res) => artField(planePoint(c, res, ART.halfHeight), state), 0.1);
            assert.ok(report.compared > 0.8 * 160 * 80, JSON.stringify(report));
            assert.ok(report.worst < (session.backend === 'swiftshader' ? 1e-4 : 5e-6), JSON.stringify(report));
        });
    }

    goldenTests(session, WIDGET, [['default', DEFAULT], ['dense', { period: 0.4, blend: 0.1, warp: 0.3, rings: 14, hue: 0.85 }]]);

    test('the picture matches its float64 twin (the still shown without WebGL2)', async () => {
        await setWidgetState(session.page, WIDGET, DEFAULT);
        const gpu = await renderWidget(session.page, WIDGET, 200, 100);
        const result = compareImages(gpu, twinImage(200, 100, (c, res) => artStillColor(c, res, DEFAULT)), { channel: 3, outlierShare: 0.01 });
        assert.ok(result.ok, result.message);
    });

    behaviourTest(session, 'each knob is a slider that changes the picture', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const before = await renderWidget(session.page, WIDGET, 160, 80);
        for (const description of ['size of the repeated cell', 'blend radius of the smooth union', 'amplitude of the wave', 'contour bands per unit of distance', 'where the palette starts']) {
            const slider = session.page.locator(`[data-widget="${WIDGET}"]`).getByLabel(description);
            await slider.focus();
            await session.page.keyboard.press('PageUp');
            const after = await renderWidget(session.page, WIDGET, 160, 80);
            assert.ok(compareImages(after, before, { channel: 8, outlierShare: 0.02 }).ok === false, `${description} did not change the picture`);
            await session.page.keyboard.press('PageDown');
        }
        assert.deepEqual(await widgetState(session.page, WIDGET), DEFAULT);
    });

    behaviourTest(session, 'Save PNG downloads a PNG of the picture as drawn, at the canvas size', async () => {
        await setWidgetState(session.page, WIDGET, { period: 0.7, hue: 0.3 });
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const [download] = await Promise.all([session.page.waitForEvent('download'), figure.getByRole('button', { name: 'Save PNG' }).click()]);
        assert.equal(download.suggestedFilename(), `${WIDGET}.png`);
        const file = readFileSync((await download.path())!);
        assert.deepEqual([...file.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'not a PNG signature');
        const png = PNG.sync.read(file);
        const size = await figure.locator('canvas').evaluate((canvas: HTMLCanvasElement) => [canvas.width, canvas.height]);
        assert.deepEqual([png.width, png.height], size);
        const drawn = await renderWidget(session.page, WIDGET, png.width, png.height);
        const comparison = compareImages({ width: png.width, height: png.height, data: new Uint8Array(png.data) }, drawn, TOLERANCE[session.backend]);
        assert.ok(comparison.ok, comparison.message);
    });
});
