// The fractals figure on both back ends: the GPU's marches against the float64 twin at pixel
// centres (silhouettes masked) and against a reference march of tiny steps, the bounding volume's
// saving, the lit colours against the twin, goldens, the orbiting camera by mouse, touch and keys,
// the count announced, coarse frames only while knobs move, and the code panel as compiled.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { nextFrame } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { onBorder } from '../helpers/twin-compare.ts';
import { twinImage, widgetSource, widgetState } from '../helpers/plane.ts';
import { type RawPixels, renderRaw, renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { MARCH_STATUS_BY_CODE, type MarchResult, raymarch } from '../../lib/march.ts';
import { type FractalView, type Orbit, FRACTALS, distanceOutside, eyeInSolid, fractalColor, fractalField, lipschitzOf, orbitEye } from '../../lib/scenes/fractals.ts';
import { pixelRays, referenceMarches, scoreAgainstReference } from '../../lib/scenes/fractal-reference.ts';
import { screenUv } from '../../lib/scenes/first-light.ts';
import { GOVERNOR } from '../../lib/frame-governor.ts';

const PAGE = 'levels/5-worlds.html';
const DEFAULTS = { fractal: 'mandelbulb', power: 8, bulbIterations: 8, spongeIterations: 4, lipschitz: 1.25, bounding: true, stepCost: false, yaw: 0.6, pitch: 0.45, distance: 2.7 };
type State = typeof DEFAULTS;
const [WIDTH, HEIGHT] = [96, 48];

function viewOf(state: State): { view: FractalView; orbit: Orbit } {
    const menger = state.fractal === 'menger';
    return {
        view: { fractal: menger ? 'menger' : 'mandelbulb', power: state.power, iterations: menger ? state.spongeIterations : state.bulbIterations, bounding: state.bounding, lipschitz: state.lipschitz },
        orbit: { yaw: state.yaw, pitch: state.pitch, distance: state.distance },
    };
}

function twinMarches(state: State, width: number, height: number): MarchResult[] {
    const { view, orbit } = viewOf(state);
    const map = fractalField(view);
    return pixelRays(orbit, width, height).map((rd) => raymarch(map, orbitEye(orbit), rd, { ...FRACTALS.march, lipschitz: lipschitzOf(view) }));
}

const gpuMarch = (raw: RawPixels, i: number) => ({ t: raw.data[i * 4], steps: raw.data[i * 4 + 1], status: MARCH_STATUS_BY_CODE[raw.data[i * 4 + 2]] });

/** Pixels whose four neighbours share the twin's status: the silhouette band is masked. */
function interior(twin: MarchResult[], width: number, height: number): number[] {
    const kept: number[] = [];
    for (let y = 1; y < height - 1; y++) {
        for (let x = 1; x < width - 1; x++) {
            const i = y * width + x;
            if (!onBorder(width, height, x, y, (nx, ny) => twin[ny * width + nx].status !== twin[i].status)) kept.push(i);
        }
    }
    return kept;
}

async function canvasTouchDrag(page: Page, dx: number, dy: number): Promise<void> {
    const box = (await page.locator('[data-widget="fractals"] .stage-canvas').boundingBox())!;
    const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
    const session = await page.context().newCDPSession(page);
    await session.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 1 });
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
    for (let i = 1; i <= 5; i++) await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + (dx * i) / 5, y: y + (dy * i) / 5 }] });
    await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await session.detach();
}

forEachBackend('fractals', PAGE, (session) => {
    const cases: [string, Partial<State>][] = [
        ['the Mandelbulb', {}],
        ['the Mandelbulb at power 3, 12 iterations, without the bounding volume', { power: 3, bulbIterations: 12, bounding: false }],
        ['the Menger sponge', { fractal: 'menger' }],
        ['the Menger sponge from inside its tunnel', { fractal: 'menger', spongeIterations: 6, yaw: 0, pitch: 0, distance: 0.6 }],
    ];
    for (const [name, patch] of cases) {
        test(`its marches agree with the twin away from silhouettes: ${name}`, async () => {
            const state = { ...DEFAULTS, ...patch };
            await setWidgetState(session.page, 'fractals', state);
            const raw = await renderRaw(session.page, 'fractals', WIDTH, HEIGHT);
            const twin = twinMarches(state, WIDTH, HEIGHT);
            const kept = interior(twin, WIDTH, HEIGHT);
            let statusDisagree = 0, depthOff = 0, stepsOff = 0;
            for (const i of kept) {
                const gpu = gpuMarch(raw, i);
                if (gpu.status !== twin[i].status) statusDisagree++;
                else if (gpu.status === 'hit' && Math.abs(gpu.t - twin[i].t) > 1e-2 * twin[i].t) depthOff++;
                if (Math.abs(gpu.steps - twin[i].steps) > 2) stepsOff++;
            }
            const report = JSON.stringify({ kept: kept.length, statusDisagree, depthOff, stepsOff });
            assert.ok(kept.length > 0.6 * WIDTH * HEIGHT, report);
            assert.ok(statusDisagree <= 0.01 * kept.length, report);
            assert.ok(depthOff <= 0.01 * kept.length, report);
            assert.ok(stepsOff <= 0.03 * kept.length, report);
            assert.ok(twin.some((m) => m.status === 'hit'), 'some pixel hits');
        });
    }

    test('against a reference march of tiny steps the GPU misses almost nothing at the default step, and close up at power 2 more at f / 1 than at f / 2.5', async () => {
        // Smaller than the other checks: the reference march is long.
        const [width, height] = [64, 32];
        const score = async (patch: Partial<State>) => {
            const state = { ...DEFAULTS, ...patch };
            const { view, orbit } = viewOf(state);
            const reference = referenceMarches(view, orbit, pixelRays(orbit, width, height));
            await setWidgetState(session.page, 'fractals', state);
            const raw = await renderRaw(session.page, 'fractals', width, height);
            return scoreAgainstReference(reference.map((_, i) => gpuMarch(raw, i)), reference);
        };
        const atDefault = await score({});
        assert.ok(atDefault.misses + atDefault.tunnelled <= 0.005 * atDefault.referenceHits, JSON.stringify(atDefault));
        const close = { power: 2, yaw: 2.0, pitch: -0.3, distance: 1.9 };
        const trusting = await score({ ...close, lipschitz: 1 });
        const safe = await score({ ...close, lipschitz: 2.5 });
        assert.ok(safe.misses + safe.tunnelled <= 0.005 * safe.referenceHits, JSON.stringify(safe));
        assert.ok(trusting.misses + trusting.tunnelled > safe.misses + safe.tunnelled, `f / 1 ${JSON.stringify(trusting)}, f / 2.5 ${JSON.stringify(safe)}`);
    });

    // Outside its cube the folded sponge's value already is the cube's distance: its volume saves time per evaluation, not evaluations.
    for (const [fractal, saving] of [['mandelbulb', 0.9], ['menger', 1.01]] as const) {
        test(`the ${fractal}’s bounding volume leaves at most ${saving} × the evaluations on the GPU and changes almost no pixel`, async () => {
            const count = async (bounding: boolean) => {
                await setWidgetState(session.page, 'fractals', { ...DEFAULTS, fractal, bounding });
                return session.page.evaluate(() => {
                    const widget = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="fractals"]')!)! as unknown as { countEvaluations(): { evaluations: number } };
                    return widget.countEvaluations().evaluations;
                });
            };
            const [bounded, unbounded] = [await count(true), await count(false)];
            assert.ok(bounded <= saving * unbounded, `${bounded} against ${unbounded} evaluations per pixel`);
            const withVolume = await renderRaw(session.page, 'fractals', WIDTH, HEIGHT);
            await setWidgetState(session.page, 'fractals', { bounding: true });
            const without = await renderRaw(session.page, 'fractals', WIDTH, HEIGHT);
            let changed = 0;
            for (let i = 0; i < WIDTH * HEIGHT; i++) if (withVolume.data[i * 4 + 2] !== without.data[i * 4 + 2]) changed++;
            assert.ok(changed <= 0.01 * WIDTH * HEIGHT, `${changed} pixels changed status`);
        });
    }

    test('the lit picture matches the twin’s colours away from silhouettes', async () => {
        await setWidgetState(session.page, 'fractals', DEFAULTS);
        const image = await renderWidget(session.page, 'fractals', WIDTH, HEIGHT);
        const { view, orbit } = viewOf(DEFAULTS);
        const twin = twinImage(WIDTH, HEIGHT, (fragCoord, resolution) => fractalColor(view, orbit, screenUv(fragCoord, resolution)));
        const marches = twinMarches(DEFAULTS, WIDTH, HEIGHT);
        let compared = 0, close = 0;
        for (const i of interior(marches, WIDTH, HEIGHT)) {
            const [x, y] = [i % WIDTH, HEIGHT - 1 - Math.floor(i / WIDTH)]; // the images are top-down
            const j = (y * WIDTH + x) * 4;
            compared++;
            if ([0, 1, 2].every((c) => Math.abs(image.data[j + c] - twin.data[j + c]) <= 8)) close++;
        }
        assert.ok(close >= 0.9 * compared, `${close} of ${compared} pixels within 8/255`);
    });

    goldenTests(session, 'fractals', [
        ['mandelbulb', DEFAULTS], ['mandelbulb-cost', { ...DEFAULTS, stepCost: true }],
        ['menger', { ...DEFAULTS, fractal: 'menger' }], ['mandelbulb-power-3', { ...DEFAULTS, power: 3 }],
    ]);

    behaviourTest(session, 'while knobs move the governor draws fewer pixels, and a full-resolution frame follows once they rest', async () => {
        await session.page.locator('[data-widget="fractals"] .stage-canvas').scrollIntoViewIfNeeded();
        await setWidgetState(session.page, 'fractals', DEFAULTS);
        const atRest = () => session.page.waitForFunction(() => {
            const c = document.querySelector<HTMLCanvasElement>('[data-widget="fractals"] .stage-canvas')!;
            return c.width === c.clientWidth;
        }, undefined, { timeout: 20_000 });
        await atRest();
        // A knob moved frame after frame, as a hand drags it: each width is read in the animation frame
        // just after the widget's own frame callback. A Mandelbulb frame costs a software rasterizer far
        // more than the 33 ms budget, so the governor, timing frames by GPU fences, draws it smaller.
        const [widths, cssWidth] = await session.page.evaluate(() => new Promise<[number[], number]>((resolve) => {
            const canvas = document.querySelector<HTMLCanvasElement>('[data-widget="fractals"] .stage-canvas')!;
            const widget = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="fractals"]')!)!;
            const widths: number[] = [];
            const move = () => {
                if (widths.length === 8) return resolve([widths, canvas.clientWidth]);
                widget.set({ power: 7 + widths.length / 10 });
                requestAnimationFrame(() => (widths.push(canvas.width), move()));
            };
            move();
        }));
        const least = Math.round(cssWidth * GOVERNOR.minScale);
        assert.ok(widths.every((w) => w >= least - 1 && w <= cssWidth), `${widths} against ${cssWidth}`);
        assert.ok(widths.some((w) => w < cssWidth), `every moving frame drawn at full size: ${widths}`);
        await atRest();
    });

    behaviourTest(session, 'the count of evaluations per pixel is announced, and follows the knobs', async () => {
        // The readout must come to show the GPU's count for the state just set: waiting only for some
        // change could catch the late rest of an earlier change under load.
        const countAfter = async (patch: Partial<State>) => {
            await setWidgetState(session.page, 'fractals', patch);
            const counted = await session.page.evaluate(() => {
                const widget = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="fractals"]')!)! as unknown as { countEvaluations(): { evaluations: number } };
                return widget.countEvaluations().evaluations.toFixed(1);
            });
            await session.page.waitForFunction((counted) => document.querySelector('[data-widget="fractals"] output[aria-live="polite"]')!.textContent!.startsWith(`${counted} evaluations`), counted, { timeout: 10_000 });
            return Number(counted);
        };
        await setWidgetState(session.page, 'fractals', DEFAULTS);
        const without = await countAfter({ bounding: false });
        const withVolume = await countAfter({ bounding: true });
        assert.ok(withVolume > 0 && withVolume < without, `${withVolume} with the volume, ${without} without`);
    });

    // After the CDP touch emulation of this test the coarse-frame check above did not hold; it runs first.
    behaviourTest(session, 'a mouse drag, a finger and the arrow keys turn the camera; + moves it nearer', async () => {
        await setWidgetState(session.page, 'fractals', DEFAULTS);
        const canvas = session.page.locator('[data-widget="fractals"] .stage-canvas');
        await canvas.scrollIntoViewIfNeeded();
        const box = (await canvas.boundingBox())!;
        await session.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        await session.page.mouse.down();
        await session.page.mouse.move(box.x + box.width / 2 + 50, box.y + box.height / 2 - 20, { steps: 4 });
        await session.page.mouse.up();
        let state = await widgetState(session.page, 'fractals');
        assert.ok(Math.abs((state.yaw as number) - (DEFAULTS.yaw - 0.5)) < 1e-9 && Math.abs((state.pitch as number) - (DEFAULTS.pitch - 0.2)) < 1e-9, JSON.stringify(state));
        await canvasTouchDrag(session.page, -30, 0);
        state = await widgetState(session.page, 'fractals');
        assert.ok(Math.abs((state.yaw as number) - (DEFAULTS.yaw - 0.2)) < 1e-6, `after the finger: ${JSON.stringify(state)}`);
        await canvas.focus();
        await session.page.keyboard.press('ArrowLeft');
        await session.page.keyboard.press('+');
        state = await widgetState(session.page, 'fractals');
        assert.ok(Math.abs((state.yaw as number) - (DEFAULTS.yaw - 0.15)) < 1e-6, JSON.stringify(state));
        assert.ok(Math.abs((state.distance as number) - DEFAULTS.distance * 0.9) < 1e-9, JSON.stringify(state));
    });

    behaviourTest(session, 'a camera inside the solid sees one colour and is told why, with a button that steps it back out', async () => {
        const figure = session.page.locator('[data-widget="fractals"]');
        const note = figure.locator('.stage-inside');
        await figure.scrollIntoViewIfNeeded();
        await setWidgetState(session.page, 'fractals', { ...DEFAULTS, distance: 0.3 });
        await nextFrame(session.page);
        assert.equal(await note.isVisible(), true);
        assert.match(await note.textContent() ?? '', /inside the bulb: every ray starts in the solid and stops at its first step/);
        const inside = await renderWidget(session.page, 'fractals', WIDTH, HEIGHT);
        assert.ok(new Set(inside.data.filter((_, i) => i % 4 === 1)).size <= 2, 'inside, the picture is one colour');
        const { view, orbit } = viewOf({ ...DEFAULTS, distance: 0.3 });
        const outside = distanceOutside(view, orbit);
        // The nearest distance out along the same direction, on the knob's 0.05 steps.
        assert.ok(eyeInSolid(view, { ...orbit, distance: outside - 0.05 }) && !eyeInSolid(view, { ...orbit, distance: outside }), `${outside}`);
        await note.getByRole('button', { name: `Step back out to ${outside.toFixed(2)}` }).click();
        assert.equal((await widgetState(session.page, 'fractals')).distance, outside);
        await nextFrame(session.page);
        assert.equal(await note.isVisible(), false);
        const seen = await renderWidget(session.page, 'fractals', WIDTH, HEIGHT);
        assert.ok(new Set(seen.data.filter((_, i) => i % 4 === 1)).size > 40, 'outside, the bulb shows');
        // In the sponge's empty central tunnel the camera is outside the solid: walls, and no note.
        await setWidgetState(session.page, 'fractals', { ...DEFAULTS, fractal: 'menger', spongeIterations: 6, yaw: 0, pitch: 0, distance: 0.6 });
        await nextFrame(session.page);
        assert.equal(await note.isVisible(), false);
    });

    behaviourTest(session, 'its code panel shows the library’s fractal and the step factor as compiled', async () => {
        await setWidgetState(session.page, 'fractals', { ...DEFAULTS, lipschitz: 1.5 });
        await session.page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
        const bulb = await widgetSource(session.page, 'fractals');
        assert.match(bulb, /float sdMandelbulb\(vec3 p, float power, int iterations\)/);
        assert.match(bulb, /#define MAP_LIPSCHITZ 1\.5\n/);
        assert.match(bulb, /#define BOUNDING_VOLUME\n/);
        await setWidgetState(session.page, 'fractals', { fractal: 'menger', bounding: false });
        await session.page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
        const sponge = await widgetSource(session.page, 'fractals');
        assert.match(sponge, /#define MAP_LIPSCHITZ 1\.0\n/);
        assert.match(sponge, /#define FRACTAL_MENGER\n/);
        assert.doesNotMatch(sponge, /#define BOUNDING_VOLUME/);
    });

    test('nothing reached the console', () => {
        assert.deepEqual(session.problems.console, []);
        assert.deepEqual(session.problems.foreignRequests, []);
    });
});
