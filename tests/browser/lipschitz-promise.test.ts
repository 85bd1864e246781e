// The Lipschitz figure on both back ends: the box's field against its twin, goldens, the yellow
// circles never crossing the box in the GPU's own field, and both probes moved by pointer and keys.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { waitForWidget } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { renderRaw, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, mouseDrag, pagePoint, widgetState } from '../helpers/plane.ts';
import { PROMISE, promiseField, promiseSides } from '../../lib/scenes/lipschitz-promise.ts';
import { planePixel, planePoint } from '../../lib/plane.ts';
import type { Vec2 } from '../../lib/vec.ts';

const WIDGET = 'lipschitz-promise';

forEachBackend('Lipschitz promise', 'levels/1-distance.html', (session) => {
    test('the field matches the float64 twin at pixel centres', async () => {
        const report = await compareChannel(session.page, WIDGET, 160, 80, 0, (c, res) => promiseField(planePoint(c, res, PROMISE.halfHeight)));
        assert.equal(report.compared, 160 * 80);
        assert.ok(report.worst < 2e-6, JSON.stringify(report));
    });

    goldenTests(session, WIDGET, [['default', { px: -1.25, py: 0.55, qx: 0.95, qy: -0.6 }], ['one-inside', { px: 0.2, py: 0.1, qx: 1.3, qy: 0.9 }]]);

    for (const [px, py] of [[-1.25, 0.55], [1.4, -0.9], [0.1, 0.05], [0.75, 0.5]]) {
        test(`every GPU pixel on the safety circle around (${px}, ${py}) is on the probe's side of the box`, async () => {
            await setWidgetState(session.page, WIDGET, { px, py });
            const [width, height] = [320, 160];
            const raw = await renderRaw(session.page, WIDGET, width, height);
            const pixel = planePixel([width, height], PROMISE.halfHeight);
            const f = promiseField([px, py]);
            let onCircle = 0;
            let wrongSide = 0;
            for (let y = 0; y < height; y++) {
                for (let x = 0; x < width; x++) {
                    const p = planePoint([x + 0.5, y + 0.5], [width, height], PROMISE.halfHeight);
                    if (Math.abs(Math.hypot(p[0] - px, p[1] - py) - Math.abs(f)) > 0.5 * pixel) continue;
                    onCircle++;
                    // A pixel half a pixel off the circle may be half a pixel over the line.
                    if (Math.sign(f) * raw.data[(y * width + x) * 4] < -0.5 * pixel) wrongSide++;
                }
            }
            assert.ok(onCircle > 20, `only ${onCircle} pixels on the circle`);
            assert.equal(wrongSide, 0);
        });
    }

    behaviourTest(session, 'the readout states both sides of the promise, and dragging q with the mouse changes them as the geometry says', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const target: Vec2 = [0.2, 0.1];
        await mouseDrag(session.page, WIDGET, [0.95, -0.6], target, PROMISE.halfHeight);
        const state = await widgetState(session.page, WIDGET);
        const q: Vec2 = [Number(state.qx), Number(state.qy)];
        assert.ok(Math.hypot(q[0] - target[0], q[1] - target[1]) < 0.02, JSON.stringify(state));
        assert.deepEqual([state.px, state.py], [-1.25, 0.55], 'p moved too');
        const { change, distance } = promiseSides([-1.25, 0.55], q);
        const readout = await session.page.locator(`[data-widget="${WIDGET}"] output`).nth(1).textContent();
        assert.equal(readout, `|f(p) − f(q)| = ${change.toFixed(3)} ≤ |p − q| = ${distance.toFixed(3)}`);
    });

    behaviourTest(session, 'p starts selected, Space switches to q, and the arrow keys move only the selected probe', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        await setWidgetState(session.page, WIDGET, { px: -1, py: 0.5, qx: 1, qy: -0.5 });
        await session.page.locator(`[data-widget="${WIDGET}"] canvas`).focus();
        await session.page.keyboard.press('ArrowRight');
        await session.page.keyboard.press(' ');
        await session.page.keyboard.press('ArrowDown');
        await session.page.keyboard.press('ArrowDown');
        const state = await widgetState(session.page, WIDGET);
        assert.ok(Math.abs(Number(state.px) + 0.98) < 1e-9 && state.py === 0.5, JSON.stringify(state));
        assert.ok(state.qx === 1 && Math.abs(Number(state.qy) + 0.54) < 1e-9, JSON.stringify(state));
    });

    behaviourTest(session, 'the picture names its probes p and q beside them, and the names follow a drag', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const state = await widgetState(session.page, WIDGET);
        const target: Vec2 = [-1.1, -0.7];
        await mouseDrag(session.page, WIDGET, [Number(state.qx), Number(state.qy)], target, PROMISE.halfHeight);
        const moved = await widgetState(session.page, WIDGET);
        for (const [name, point] of [['p', [moved.px, moved.py]], ['q', [moved.qx, moved.qy]]] as const) {
            const label = figure.locator('.point-label', { hasText: new RegExp(`^${name}$`) });
            const box = (await label.boundingBox())!;
            const [x, y] = await pagePoint(session.page, WIDGET, [Number(point[0]), Number(point[1])], PROMISE.halfHeight);
            // Just above and to the right of its point: close, and clear of the handle's own disc.
            assert.ok(box.x > x && box.x < x + 20 && box.y + box.height < y + 2 && box.y + box.height > y - 30, `${name} at ${JSON.stringify(box)}, its point at (${x}, ${y})`);
        }
    });
});
