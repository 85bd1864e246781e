// The distance probe on both back ends: the circle's field against the twin at pixel centres, its
// goldens, the yellow ruler where the geometry puts it, and the probe moved by mouse, touch and keys.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { waitForWidget } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { compareImages } from '../helpers/images.ts';
import { renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, mouseDrag, touchDrag, twinImage, widgetState } from '../helpers/plane.ts';
import { PROBE, nearestOnCircle, probeField, probeStillColor } from '../../lib/scenes/distance-probe.ts';
import { planePoint } from '../../lib/plane.ts';
import { sdCircle } from '../../lib/sdf.ts';
import type { Vec2 } from '../../lib/vec.ts';

const WIDGET = 'distance-probe';

forEachBackend('distance probe', 'levels/1-distance.html', (session) => {
    for (const [radius, width, height] of [[0.6, 160, 80], [0.95, 90, 60]]) {
        test(`the field matches the float64 twin at pixel centres (r = ${radius}, ${width}×${height})`, async () => {
            await setWidgetState(session.page, WIDGET, { radius });
            const report = await compareChannel(session.page, WIDGET, width, height, 0, (c, res) => probeField(planePoint(c, res, PROBE.halfHeight), radius));
            assert.equal(report.compared, width * height);
            assert.ok(report.worst < 2e-6, JSON.stringify(report));
        });
    }

    goldenTests(session, WIDGET, [['default', { px: 1.1, py: 0.45, radius: 0.6 }], ['inside', { px: -0.2, py: -0.35, radius: 0.9 }]]);

    test('the ruler is drawn yellow halfway between the probe and the nearest boundary point, and nowhere it is not', async () => {
        const state = { px: 1.1, py: 0.45, radius: 0.6 };
        await setWidgetState(session.page, WIDGET, state);
        const [width, height] = [320, 160];
        const image = await renderWidget(session.page, WIDGET, width, height);
        const at = (p: Vec2) => {
            // planePoint inverted: field point to a top-down image row and column.
            const x = Math.floor((p[0] / PROBE.halfHeight) * (height / 2) + width / 2);
            const y = Math.floor(height / 2 - (p[1] / PROBE.halfHeight) * (height / 2));
            return Array.from(image.data.slice((y * width + x) * 4, (y * width + x) * 4 + 3));
        };
        const foot = nearestOnCircle([state.px, state.py], state.radius);
        const [r, g, b] = at([(state.px + foot[0]) / 2, (state.py + foot[1]) / 2]);
        assert.ok(r > 220 && g > 180 && b < 130, `ruler midpoint is rgb(${r}, ${g}, ${b})`);
        const [r2, g2, b2] = at([-(state.px + foot[0]) / 2, (state.py + foot[1]) / 2]);
        assert.ok(!(r2 > 220 && g2 > 180 && b2 < 130), `the mirror image of the ruler is yellow too: rgb(${r2}, ${g2}, ${b2})`);
    });

    test('the picture, ruler and ring included, matches its float64 twin (the still shown without WebGL2)', async () => {
        await setWidgetState(session.page, WIDGET, { px: 1.1, py: 0.45, radius: 0.6 });
        const gpu = await renderWidget(session.page, WIDGET, 240, 120);
        const twin = twinImage(240, 120, (c, res) => probeStillColor(c, res, [1.1, 0.45], 0.6));
        const result = compareImages(gpu, twin, { channel: 3, outlierShare: 0.01 });
        assert.ok(result.ok, result.message);
    });

    behaviourTest(session, 'dragging with the mouse moves the probe to the pointer, and the readout gives f there', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const target: Vec2 = [-0.8, -0.3];
        await mouseDrag(session.page, WIDGET, [1.1, 0.45], target, PROBE.halfHeight);
        const state = await widgetState(session.page, WIDGET);
        const pixel = (2 * PROBE.halfHeight) / 450;
        assert.ok(Math.abs(Number(state.px) - target[0]) < 2 * pixel && Math.abs(Number(state.py) - target[1]) < 2 * pixel, JSON.stringify(state));
        const f = sdCircle([Number(state.px), Number(state.py)], 0.6);
        const readout = await session.page.locator(`[data-widget="${WIDGET}"] output`).first().textContent();
        assert.ok(readout?.includes(`f(p) = ${f.toFixed(3)}, outside`), readout ?? '');
    });

    behaviourTest(session, 'a finger drags the probe as the mouse does', async () => {
        const target: Vec2 = [0.1, 0.2];
        await touchDrag(session.page, WIDGET, [-0.8, -0.3], target, PROBE.halfHeight);
        const state = await widgetState(session.page, WIDGET);
        assert.ok(Math.abs(Number(state.px) - target[0]) < 0.02 && Math.abs(Number(state.py) - target[1]) < 0.02, JSON.stringify(state));
        const readout = await session.page.locator(`[data-widget="${WIDGET}"] output`).first().textContent();
        assert.match(readout ?? '', /f\(p\) = -0\.\d{3}, inside/);
    });

    behaviourTest(session, 'at devicePixelRatio 2 the drawing buffer doubles and a drag still lands where the pointer is', async () => {
        const context = await session.browser.newContext({ viewport: { width: 900, height: 700 }, deviceScaleFactor: 2 });
        const hiDpi = await context.newPage();
        await hiDpi.goto(`${session.site.url}levels/1-distance.html`);
        await waitForWidget(hiDpi, WIDGET);
        const canvas = hiDpi.locator(`[data-widget="${WIDGET}"] canvas`);
        const sizes = await canvas.evaluate((c: HTMLCanvasElement) => [c.width, c.height, c.clientWidth, c.clientHeight]);
        assert.ok(Math.abs(sizes[0] - 2 * sizes[2]) <= 1 && Math.abs(sizes[1] - 2 * sizes[3]) <= 1, `buffer ${sizes}`);
        const target: Vec2 = [-1.3, 0.7];
        await mouseDrag(hiDpi, WIDGET, [1.1, 0.45], target, PROBE.halfHeight);
        const state = await widgetState(hiDpi, WIDGET);
        assert.ok(Math.hypot(Number(state.px) - target[0], Number(state.py) - target[1]) < 0.01, JSON.stringify(state));
        await context.close();
    });

    behaviourTest(session, 'arrow keys on the focused picture move the probe by 0.02, Shift by 0.1, and the ruler follows', async () => {
        await setWidgetState(session.page, WIDGET, { px: 1, py: 0, radius: 0.6 });
        await session.page.locator(`[data-widget="${WIDGET}"] canvas`).focus();
        for (let i = 0; i < 5; i++) await session.page.keyboard.press('ArrowLeft');
        await session.page.keyboard.press('Shift+ArrowUp');
        const state = await widgetState(session.page, WIDGET);
        assert.ok(Math.abs(Number(state.px) - 0.9) < 1e-9 && Math.abs(Number(state.py) - 0.1) < 1e-9, JSON.stringify(state));
        const expected = Math.hypot(0.9, 0.1) - 0.6;
        const ruler = await session.page.locator(`[data-widget="${WIDGET}"] output`).nth(1).textContent();
        assert.ok(ruler?.endsWith(`length ${expected.toFixed(3)}`), ruler ?? '');
        assert.ok(await session.page.evaluate(() => document.activeElement?.tagName === 'CANVAS'), 'the canvas lost focus');
    });

    behaviourTest(session, 'the radius slider resizes the circle the readout measures', async () => {
        await setWidgetState(session.page, WIDGET, { px: 1, py: 0, radius: 0.6 });
        const slider = session.page.locator(`[data-widget="${WIDGET}"] input[type="range"]`);
        await slider.focus();
        await session.page.keyboard.press('End');
        assert.equal((await widgetState(session.page, WIDGET)).radius, 1);
        assert.match(await session.page.locator(`[data-widget="${WIDGET}"] output`).first().textContent() ?? '', /f\(p\) = 0\.000, on the boundary/);
    });

    behaviourTest(session, 'a probe moved by keys onto the rim reads "on the boundary", and one step in reads inside, as the twin says', async () => {
        await setWidgetState(session.page, WIDGET, { px: 0.64, py: 0, radius: 0.6 });
        await session.page.locator(`[data-widget="${WIDGET}"] canvas`).focus();
        const readout = session.page.locator(`[data-widget="${WIDGET}"] output`).first();
        for (const [presses, expected] of [[2, /f\(p\) = 0\.000, on the boundary$/], [1, /f\(p\) = -0\.020, inside$/]] as const) {
            for (let i = 0; i < presses; i++) await session.page.keyboard.press('ArrowLeft');
            const state = await widgetState(session.page, WIDGET);
            const f = probeField([Number(state.px), Number(state.py)], 0.6);
            assert.equal(f.toFixed(3).replace(/^-0\.000$/, '0.000') === '0.000', presses === 2, `twin f = ${f}`);
            assert.match(await readout.textContent() ?? '', expected, `twin f = ${f}`);
        }
    });
});
