// The Boolean workbench on both back ends: the result and both input fields against the twin for
// every operation, goldens, and the shapes dragged by mouse and keys with honest labels in the readout.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { nextFrame, waitForWidget } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { renderRaw, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, mouseDrag, widgetState } from '../helpers/plane.ts';
import { BOOLEAN_OPS, WORKBENCH, boxField, circleField, shapesOverlap, workbenchField } from '../../lib/scenes/boolean-workbench.ts';
import { planePoint } from '../../lib/plane.ts';
import type { Vec2 } from '../../lib/vec.ts';

const WIDGET = 'boolean-workbench';

forEachBackend('Boolean workbench', 'levels/2-algebra.html', (session) => {
    const a: Vec2 = [-0.2, 0.3], b: Vec2 = [0.4, -0.05];
    for (const op of BOOLEAN_OPS) {
        test(`${op}: the result and both inputs match the float64 twin at pixel centres`, async () => {
            await setWidgetState(session.page, WIDGET, { op, ax: a[0], ay: a[1], bx: b[0], by: b[1] });
            const at = (c: Vec2, res: Vec2) => planePoint(c, res, WORKBENCH.halfHeight);
            const result = await compareChannel(session.page, WIDGET, 128, 64, 0, (c, res) => workbenchField(at(c, res), op, a, b));
            const circle = await compareChannel(session.page, WIDGET, 128, 64, 1, (c, res) => circleField(at(c, res), a));
            const box = await compareChannel(session.page, WIDGET, 128, 64, 2, (c, res) => boxField(at(c, res), b));
            for (const report of [result, circle, box]) assert.ok(report.worst < 2e-6, JSON.stringify(report));
        });
    }

    goldenTests(session, WIDGET, [
        ['union', { op: 'union', ax: -0.35, ay: 0.1, bx: 0.3, by: -0.1 }],
        ['intersection', { op: 'intersection', ax: 0.1, ay: 0.2, bx: 0.3, by: -0.1 }],
        ['subtraction', { op: 'subtraction', ax: 0.6, ay: 0.2, bx: 0.2, by: 0 }],
    ]);

    behaviourTest(session, 'the operation is picked with radio buttons, and the readout says where the result is exact', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const honesty = figure.locator('output').nth(1);
        assert.match(await honesty.textContent() ?? '', /^bound, L = 1: exact outside the result/);
        await figure.getByLabel('subtraction max(−a, b)').check();
        await nextFrame(session.page);
        assert.match(await honesty.textContent() ?? '', /^bound, L = 1: exact inside the result/);
        assert.match(await figure.locator('output').first().textContent() ?? '', /^opSubtraction\(a, b\) = max\(−a, b\)/);
    });

    behaviourTest(session, 'the mouse drags the circle by its centre and leaves the box where it was', async () => {
        const target: Vec2 = [-1.2, -0.5];
        await mouseDrag(session.page, WIDGET, [-0.35, 0.1], target, WORKBENCH.halfHeight);
        const state = await widgetState(session.page, WIDGET);
        assert.ok(Math.hypot(Number(state.ax) - target[0], Number(state.ay) - target[1]) < 0.02, JSON.stringify(state));
        assert.deepEqual([state.bx, state.by], [0.3, -0.1]);
        assert.match(await session.page.locator(`[data-widget="${WIDGET}"] output`).first().textContent() ?? '', /circle a at \(-1\.2\d, -0\.(49|50|51)\)/);
    });

    behaviourTest(session, 'on the focused picture, Space selects the other shape and the arrow keys move it', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        await session.page.locator(`[data-widget="${WIDGET}"] canvas`).focus();
        await session.page.keyboard.press(' ');
        for (let i = 0; i < 5; i++) await session.page.keyboard.press('ArrowUp');
        const state = await widgetState(session.page, WIDGET);
        assert.deepEqual([state.ax, state.ay], [-0.35, 0.1]);
        assert.ok(state.bx === 0.3 && Math.abs(Number(state.by) - 0) < 1e-9, JSON.stringify(state));
        assert.match(await session.page.locator(`[data-widget="${WIDGET}"] output`).first().textContent() ?? '', /box b at \(0\.30, 0\.00\)/);
    });

    test('dragged apart, the readout drops the crossing corners and the bite, as the GPU picture does', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const honesty = figure.locator('output').nth(1);
        /** Pixels inside the result, the circle and the box in the GPU's own field values. */
        const insideCounts = async () => {
            const raw = await renderRaw(session.page, WIDGET, 128, 64);
            const count = (channel: number) => raw.data.filter((f, i) => i % 4 === channel && f < 0).length;
            return { result: count(0), circle: count(1), box: count(2) };
        };
        const apart: Vec2 = [-1.4, 0.5];
        await mouseDrag(session.page, WIDGET, [-0.35, 0.1], apart, WORKBENCH.halfHeight);
        const state = await widgetState(session.page, WIDGET);
        assert.equal(shapesOverlap([Number(state.ax), Number(state.ay)], [0.3, -0.1]), false, JSON.stringify(state));
        await figure.getByLabel('intersection max(a, b)').check();
        await nextFrame(session.page);
        assert.equal((await insideCounts()).result, 0);
        assert.match(await honesty.textContent() ?? '', /the result is empty/);
        assert.doesNotMatch(await honesty.textContent() ?? '', /corners/);
        await figure.getByLabel('subtraction max(−a, b)').check();
        await nextFrame(session.page);
        const bitten = await insideCounts();
        assert.equal(bitten.result, bitten.box);
        assert.match(await honesty.textContent() ?? '', /^bound, L = 1: exact everywhere here: .*the whole box/);
        assert.doesNotMatch(await honesty.textContent() ?? '', /near the bite/);
        await figure.getByLabel('union min(a, b)').check();
        await nextFrame(session.page);
        const joined = await insideCounts();
        assert.equal(joined.result, joined.circle + joined.box);
        assert.match(await honesty.textContent() ?? '', /^bound, L = 1: exact everywhere here/);

        await mouseDrag(session.page, WIDGET, [Number(state.ax), Number(state.ay)], [0, 0], WORKBENCH.halfHeight);
        await figure.getByLabel('intersection max(a, b)').check();
        await nextFrame(session.page);
        assert.ok((await insideCounts()).result > 0);
        assert.match(await honesty.textContent() ?? '', /corners where the outlines cross/);
        await figure.getByLabel('subtraction max(−a, b)').check();
        await nextFrame(session.page);
        const overlapping = await insideCounts();
        assert.ok(overlapping.result < overlapping.box);
        assert.match(await honesty.textContent() ?? '', /near the bite/);
    });
});
