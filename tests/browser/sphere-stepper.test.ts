// The sphere-trace stepper on both back ends: the GPU's own march of the reader's ray ends where
// the float64 twin's does, its picture is the blob's slice, its goldens hold, and dragging and
// keyboard aiming change the step count as the geometry says (head-on few, grazing many).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { nextFrame, openPage, waitForWidgets } from '../helpers/browser.ts';
import { assertGolden, behaviourTest, forEachBackend } from '../helpers/suite.ts';
import { pagePicture } from '../helpers/transfer.ts';
import { renderRaw, setWidgetState } from '../helpers/widgets.ts';
import { MARCH_STATUS_BY_CODE, type MarchOptions, type MarchResult, raymarch } from '../../lib/march.ts';
import { raymarchAutoRelaxed, raymarchOverRelaxed } from '../../lib/march-relaxed.ts';
import { type FieldMode, type SlicePlane, firstLightField, sliceField } from '../../lib/scenes/blob.ts';
import { STEPPER, rayDirection2, stepperCanvasPoint, stepperPoint } from '../../lib/scenes/sphere-stepper.ts';

const DEGREE = Math.PI / 180;

type StepperView = { plane: SlicePlane; field: FieldMode; origin: [number, number]; angle: number; options: MarchOptions; result: MarchResult; shown: string; status: string };

/** What the stepper holds once the frame after the last change has shown it: its plane, ray, knobs, the twin's march and the readouts. */
async function readStepper(page: Page): Promise<StepperView> {
    await nextFrame(page);
    return page.evaluate(() => {
        const figure = document.querySelector<HTMLElement>('figure[data-widget="sphere-stepper"]')!;
        const widget = window.signedDistance.widgets.get(figure)! as unknown as {
            state: { originX: number; originY: number; angle: number; field: FieldMode };
            marchOptions: MarchOptions; march: { result: MarchResult }; shared: { plane: SlicePlane };
        };
        return {
            plane: widget.shared.plane, field: widget.state.field, origin: [widget.state.originX, widget.state.originY] as [number, number], angle: widget.state.angle,
            options: widget.marchOptions, result: widget.march.result,
            shown: figure.querySelector('.stepper-counter')!.textContent ?? '', status: figure.querySelector('.stepper-status')!.textContent ?? '',
        };
    });
}

function twinMarch(view: Pick<StepperView, 'plane' | 'field' | 'origin' | 'angle' | 'options'>): MarchResult {
    return raymarch(sliceField(view.plane, firstLightField(view.field)), view.origin, rayDirection2(view.angle), view.options);
}

/** The stage as the widget composes it (WebGL picture and drawing layer), what Save PNG writes: top-down RGBA8. */
async function stageImage(page: Page) {
    return pagePicture(page, () => new Promise<ImageData>((resolve) => {
        const figure = document.querySelector<HTMLElement>('figure[data-widget="sphere-stepper"]')!;
        window.signedDistance.widgets.get(figure)!.snapshot((canvas) => resolve(canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height)));
    }), undefined);
}

forEachBackend('sphere-trace stepper', 'levels/3-march.html', (session) => {
    const rays: [string, Record<string, number | string>][] = [
        ['the default ray', {}],
        ['a head-on ray', { angle: -4.76 * DEGREE }],
        ['a grazing ray', { angle: -22.45 * DEGREE }],
        ['a ray that misses', { angle: -40 * DEGREE }],
        ['a ray from inside the blob', { originX: 0.2, originY: -0.15 }],
        ['a ray cut short by MAX_STEPS', { angle: -22.45 * DEGREE, maxSteps: 6 }],
        ['a ray with a loose epsilon', { angle: -22.45 * DEGREE, epsilon: 0.05 }],
        ['a ray on the overestimating field', { angle: -22.45 * DEGREE, field: 'overestimate' }],
        ['a ray on the timid bound', { field: 'timid' }],
    ];
    for (const [name, patch] of rays) {
        test(`the GPU's own march ends where the twin's does: ${name}`, async () => {
            await setWidgetState(session.page, 'sphere-stepper', { originX: STEPPER.defaultRay.origin[0], originY: STEPPER.defaultRay.origin[1], angle: STEPPER.defaultRay.angle, field: 'true', ...STEPPER.march, ...patch });
            const view = await readStepper(session.page);
            const twin = twinMarch(view);
            assert.deepEqual(view.result, twin, 'the widget marches with the twin');
            const raw = await renderRaw(session.page, 'sphere-stepper', 64, 32);
            const [, t, steps, status] = raw.data.slice(0, 4);
            assert.equal(MARCH_STATUS_BY_CODE[status], twin.status);
            assert.equal(steps, twin.steps);
            assert.ok(Math.abs(t - twin.t) <= 1e-5 * (1 + twin.t), `GPU t = ${t}, twin t = ${twin.t}`);
        });
    }

    test('the picture is the field of the slice at every pixel centre', async () => {
        const view = await readStepper(session.page);
        const [width, height] = [160, 80];
        const raw = await renderRaw(session.page, 'sphere-stepper', width, height);
        const field = sliceField(view.plane, firstLightField(view.field));
        let worst = 0;
        for (let y = 0; y < height; y++) {
            for (let x = 0; x < width; x++) worst = Math.max(worst, Math.abs(raw.data[(y * width + x) * 4] - field(stepperPoint([x + 0.5, y + 0.5], [width, height]))));
        }
        assert.ok(worst < 2e-6, `field off by ${worst}`);
    });

    for (const [name, patch] of [['default', {}], ['grazing', { angle: -22.45 * DEGREE }]] as const) {
        test(`matches its golden image: ${name}`, async () => {
            await session.page.reload();
            await waitForWidgets(session.page);
            await setWidgetState(session.page, 'sphere-stepper', patch);
            await session.page.locator('[data-widget="sphere-stepper"] .stage').scrollIntoViewIfNeeded();
            assertGolden(`sphere-stepper-${name}`, await stageImage(session.page), session.backend);
        });
    }

    behaviourTest(session, 'Save PNG writes every layer: the field, the ray, its start, the safety circles and the step dots', async () => {
        await session.page.reload();
        await waitForWidgets(session.page);
        const figure = session.page.locator('[data-widget="sphere-stepper"]');
        await figure.scrollIntoViewIfNeeded();
        const [download] = await Promise.all([session.page.waitForEvent('download'), figure.getByRole('button', { name: 'Save PNG' }).click()]);
        const png = PNG.sync.read(readFileSync((await download.path())!));
        const composite = await stageImage(session.page);
        assert.deepEqual([png.width, png.height], [composite.width, composite.height]);
        let worst = 0;
        for (let i = 0; i < png.data.length; i++) worst = Math.max(worst, Math.abs(png.data[i] - composite.data[i]));
        assert.ok(worst <= 1, `the saved PNG is the composite, off by ${worst}`);
        const at = (q: readonly [number, number]) => {
            const [x, y] = stepperCanvasPoint(q, [png.width, png.height]).map(Math.floor);
            return [...png.data.subarray((y * png.width + x) * 4, (y * png.width + x) * 4 + 3)];
        };
        assert.ok(at(STEPPER.defaultRay.origin).every((c) => c > 230), `the ray's start handle is white: ${at(STEPPER.defaultRay.origin)}`);
        const view = await readStepper(session.page);
        const visits = await session.page.evaluate(() => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="sphere-stepper"]')!;
            return (window.signedDistance.widgets.get(figure)! as unknown as { march: { visits: { t: number; d: number }[] } }).march.visits;
        });
        const rd = rayDirection2(view.angle);
        // Each step's dot is yellow, and so is its safety circle's rim, one radius out across the ray.
        const yellow = (c: number[]) => c[0] > 200 && c[1] > 170 && c[2] < 120;
        // Past the first (under the start handle, its rim off the picture), circles of a few pixels hide under their own dot.
        const large = visits.slice(1).filter(({ d }) => d > 0.05);
        assert.ok(large.length >= 1, `${large.length} large circles`);
        for (const { t, d } of large) {
            const centre: [number, number] = [view.origin[0] + t * rd[0], view.origin[1] + t * rd[1]];
            assert.ok(yellow(at(centre)), `the dot at t = ${t}: ${at(centre)}`);
            const rim: [number, number] = [centre[0] - d * rd[1], centre[1] + d * rd[0]];
            const near = [-1, 0, 1].flatMap((dx) => [-1, 0, 1].map((dy) => at([rim[0] + dx * 0.004, rim[1] + dy * 0.004])));
            assert.ok(near.some(yellow), `the circle of radius ${d} at t = ${t}`);
        }
    });

    behaviourTest(session, 'dragging the start and aiming with the pointer: head-on costs few steps, grazing many', async () => {
        await session.page.reload();
        await waitForWidgets(session.page);
        const overlay = session.page.locator('[data-widget="sphere-stepper"] .stepper-overlay');
        await overlay.scrollIntoViewIfNeeded();
        const box = (await overlay.boundingBox())!;
        const size: [number, number] = [box.width, box.height];
        const onScreen = (q: [number, number]) => { const c = stepperCanvasPoint(q, size); return [box.x + c[0], box.y + c[1]] as const; };
        // Drag the start from where it is to (−1.5, 0.2).
        const from = onScreen([-1.6, 0]);
        const to = onScreen([-1.5, 0.2]);
        await session.page.mouse.move(from[0], from[1]);
        await session.page.mouse.down();
        await session.page.mouse.move(to[0], to[1], { steps: 6 });
        await session.page.mouse.up();
        let view = await readStepper(session.page);
        const pixel = 2 * STEPPER.halfHeight / Math.min(...size);
        assert.ok(Math.abs(view.origin[0] + 1.5) <= pixel && Math.abs(view.origin[1] - 0.2) <= pixel, `start at ${view.origin}`);
        assert.ok(Math.abs(view.angle - STEPPER.defaultRay.angle) < 1e-12, 'dragging the start does not turn the ray');
        // Aim at the big sphere's centre: head-on.
        const aimAt = async (q: [number, number]) => {
            const at = onScreen(q);
            await session.page.mouse.move(at[0], at[1]);
            await session.page.mouse.down();
            await session.page.mouse.up();
            return readStepper(session.page);
        };
        view = await aimAt([0.2, -0.15]);
        assert.equal(view.result.status, 'hit');
        assert.deepEqual(view.result, twinMarch(view));
        const headOn = view.result.steps;
        assert.ok(headOn <= 4, `head-on took ${headOn} steps`);
        // Aim along the tangent to the big sphere's lower side, a hair inside it: grazing.
        const centre: [number, number] = [0.2, -0.15];
        const toCentre = [centre[0] - view.origin[0], centre[1] - view.origin[1]];
        const distance = Math.hypot(toCentre[0], toCentre[1]);
        const tangent = Math.atan2(toCentre[1], toCentre[0]) - Math.asin((0.55 - 0.004) / distance);
        const far = 1.9; // aim at a point well past the sphere, so one pixel is a small angle
        view = await aimAt([view.origin[0] + far * Math.cos(tangent), view.origin[1] + far * Math.sin(tangent)]);
        assert.deepEqual(view.result, twinMarch(view));
        assert.ok(view.result.steps >= 4 * headOn, `grazing took ${view.result.steps} steps, head-on ${headOn}`);
        assert.equal(view.shown, `steps = ${view.result.steps}`);
    });

    behaviourTest(session, 'on a phone the ray’s start stays inside the picture: dragged or moved past its edge, a finger can grab it again', async () => {
        const { page, problems } = await openPage(session.browser, `${session.site.url}levels/3-march.html`, { width: 390, height: 844 });
        await waitForWidgets(page);
        const overlay = page.locator('[data-widget="sphere-stepper"] .stepper-overlay');
        await overlay.scrollIntoViewIfNeeded();
        const box = (await overlay.boundingBox())!;
        const size: [number, number] = [box.width, box.height];
        const onScreen = (q: readonly [number, number]) => { const c = stepperCanvasPoint(q, size); return { x: box.x + c[0], y: box.y + c[1] }; };
        const cdp = await page.context().newCDPSession(page);
        await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 1 });
        const touchDrag = async (from: { x: number; y: number }, to: { x: number; y: number }) => {
            await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
            for (let i = 1; i <= 6; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + (to.x - from.x) * i / 6, y: from.y + (to.y - from.y) * i / 6 }] });
            await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
        };
        const visible = (view: StepperView) => {
            const c = stepperCanvasPoint(view.origin, size);
            return c[0] >= 0 && c[0] <= size[0] && c[1] >= 0 && c[1] <= size[1];
        };
        await touchDrag(onScreen(STEPPER.defaultRay.origin), { x: box.x - 60, y: box.y + box.height / 2 });
        let view = await readStepper(page);
        assert.ok(view.origin[0] < STEPPER.defaultRay.origin[0] && visible(view), `dragged to ${view.origin}, inside ${size}`);
        await overlay.focus();
        for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowLeft');
        for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowUp');
        view = await readStepper(page);
        assert.ok(visible(view), `the keys left the start at ${view.origin}`);
        await touchDrag(onScreen(view.origin), onScreen([-1.2, 0.3]));
        view = await readStepper(page);
        const pixel = 2 * STEPPER.halfHeight / Math.min(...size);
        assert.ok(Math.hypot(view.origin[0] + 1.2, view.origin[1] - 0.3) <= 2 * pixel, `grabbed and moved to ${view.origin}`);
        await cdp.detach();
        assert.deepEqual(problems.console, []);
        await page.close();
    });

    behaviourTest(session, 'keyboard aiming: arrow keys move the start, Q and E turn it, and the count follows the geometry', async () => {
        await session.page.reload();
        await waitForWidgets(session.page);
        const overlay = session.page.locator('[data-widget="sphere-stepper"] .stepper-overlay');
        await overlay.focus();
        assert.equal(await session.page.evaluate(() => document.activeElement?.className), 'stepper-overlay');
        await session.page.keyboard.press('ArrowUp');
        await session.page.keyboard.press('ArrowRight');
        let view = await readStepper(session.page);
        assert.ok(Math.abs(view.origin[0] + 1.55) < 1e-9 && Math.abs(view.origin[1] - 0.05) < 1e-9, `start at ${view.origin}`);
        await session.page.keyboard.press('ArrowDown');
        await session.page.keyboard.press('ArrowLeft');
        // From 8.6° to −5.4°: about the direction of the big sphere's centre.
        for (let i = 0; i < 14; i++) await session.page.keyboard.press('e');
        view = await readStepper(session.page);
        assert.ok(Math.abs(view.angle - (STEPPER.defaultRay.angle - 14 * DEGREE)) < 1e-9);
        const headOn = view.result.steps;
        assert.ok(headOn <= 4 && view.result.status === 'hit', `head-on: ${JSON.stringify(view.result)}`);
        // 17° further clockwise the ray skims the big sphere's lower side.
        for (let i = 0; i < 17; i++) await session.page.keyboard.press(i % 2 ? 'E' : 'Shift+ArrowRight');
        view = await readStepper(session.page);
        assert.deepEqual(view.result, twinMarch(view));
        assert.ok(view.result.steps >= 4 * headOn, `grazing: ${view.result.steps} steps, head-on ${headOn}`);
        await session.page.keyboard.press('q');
        assert.ok(Math.abs((await readStepper(session.page)).angle - (STEPPER.defaultRay.angle - 30 * DEGREE)) < 1e-9);
    });

    behaviourTest(session, 'step, play and reset walk the march, and the status says where it stands', async () => {
        await session.page.reload();
        await waitForWidgets(session.page);
        const figure = session.page.locator('[data-widget="sphere-stepper"]');
        const button = (name: string) => figure.getByRole('button', { name, exact: true });
        const total = (await readStepper(session.page)).result.steps;
        assert.equal(await figure.locator('.stepper-status').getAttribute('aria-live'), 'polite');
        await button('Reset').click();
        let view = await readStepper(session.page);
        assert.equal(view.shown, 'steps = 0');
        assert.match(view.status, /^ready/);
        await button('Step').click();
        await button('Step').click();
        view = await readStepper(session.page);
        assert.equal(view.shown, 'steps = 2');
        assert.equal(view.status, 'marching…');
        await button('Play').click();
        // One step about every 300 ms: the count passes through the steps in between.
        const seen = new Set<string>();
        for (let polls = 0; polls < 100 && !view.status.startsWith('hit'); polls++) {
            await session.page.waitForTimeout(100);
            view = await readStepper(session.page);
            seen.add(view.shown);
        }
        assert.ok(seen.size >= 3, `play showed only ${[...seen].join(', ')}`);
        assert.equal(view.shown, `steps = ${total}`);
        assert.equal(view.status, `hit at t = ${view.result.t.toFixed(3)}`);
        await session.page.emulateMedia({ reducedMotion: 'reduce' });
        await button('Reset').click();
        await button('Play').click();
        view = await readStepper(session.page);
        assert.equal(view.shown, `steps = ${total}`, 'with reduced motion, play shows every step at once');
        await session.page.emulateMedia({ reducedMotion: 'no-preference' });
        await setWidgetState(session.page, 'sphere-stepper', { angle: -40 * DEGREE });
        assert.match((await readStepper(session.page)).status, /^miss: t = [\d.]+ passed the far limit 8\.0$/);
        await setWidgetState(session.page, 'sphere-stepper', { angle: -22.45 * DEGREE, maxSteps: 5 });
        assert.match((await readStepper(session.page)).status, /^out of steps: all MAX_STEPS = 5 used/);
    });

    behaviourTest(session, 'the convergence box plots the stepper’s ray marched three ways, with the counts the twins give', async () => {
        await session.page.reload();
        await waitForWidgets(session.page);
        await session.page.locator('#convergence summary').click();
        const box = session.page.locator('[data-plot="sphere-stepper-convergence"]');
        const counts = async () => (await box.locator('.convergence-count').allTextContents());
        for (const [angle, omega] of [[STEPPER.defaultRay.angle, 1.6], [-22.45 * DEGREE, 1.6], [-30 * DEGREE, 1.3]]) {
            await setWidgetState(session.page, 'sphere-stepper', { angle });
            const slider = box.locator('input[type="range"]');
            await slider.fill(String(omega));
            const view = await readStepper(session.page);
            const map = sliceField(view.plane, firstLightField(view.field));
            const rd = rayDirection2(view.angle);
            const plain = raymarch(map, view.origin, rd, view.options);
            const relaxed = raymarchOverRelaxed(map, view.origin, rd, { ...view.options, omega });
            const auto = raymarchAutoRelaxed(map, view.origin, rd, view.options);
            const [first, second, third] = await counts();
            assert.match(first, new RegExp(`^ω = 1 \\(the library\\): ${plain.steps} evaluations`));
            assert.equal(view.result.steps, plain.steps, 'the stepper itself stays at ω = 1');
            assert.match(second, new RegExp(`^ω = ${omega.toFixed(2)} with fall-back: ${relaxed.steps} evaluations`));
            assert.match(third, new RegExp(`^automatic relaxation: ${auto.steps} evaluations`));
            assert.equal(await box.locator('circle.series-relaxed').count(), relaxed.steps, 'one point per evaluation');
        }
    });

    behaviourTest(session, 'its code panel shows the library’s 2D raymarch loop with the knobs as set', async () => {
        await session.page.locator('[data-widget="sphere-stepper"]').scrollIntoViewIfNeeded();
        await setWidgetState(session.page, 'sphere-stepper', { maxSteps: 40, epsilon: 0.002, far: 6 });
        // The panel follows the next frame drawn on screen; wait for it rather than for a fixed count of frames.
        await session.page.waitForFunction(() => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="sphere-stepper"]')!;
            return window.signedDistance.widgets.get(figure)!.source?.source.includes('#define MAX_STEPS 40') === true;
        }, null, { timeout: 10_000 });
        const source = await session.page.evaluate(() => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="sphere-stepper"]')!;
            return window.signedDistance.widgets.get(figure)!.source?.source ?? '';
        });
        assert.match(source, /#define MAX_STEPS 40\n#define SURFACE_EPSILON 0\.002\n#define FAR_LIMIT 6\.0/);
        assert.match(source, /March raymarch\(vec2 ro, vec2 rd\)/);
        assert.doesNotMatch(source, /vec3 rd\)/, 'only the 2D march is compiled in');
    });

    test('nothing reached the console', () => {
        assert.deepEqual(session.problems.console, []);
        assert.deepEqual(session.problems.foreignRequests, []);
    });
});
