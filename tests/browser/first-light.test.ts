// First light on both back ends: its hit mask against the float64 twin at pixel centres, the
// stepper's count equal to first light's at the pixel whose ray it shows, the failure switches
// doing what the "only a bound" box says, its goldens, and the code panel as compiled.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { type PageProblems, nextFrame, openPage, reopen, waitForWidget } from '../helpers/browser.ts';
import { widgetsOn } from '../helpers/pages.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { marchAgreement, onBorder } from '../helpers/twin-compare.ts';
import { type RawPixels, renderRaw, renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { MARCH_STATUS_BY_CODE, type MarchOptions, type MarchResult, raymarch } from '../../lib/march.ts';
import { type Camera, FIELD_MODES, type FieldMode, cameraRay, firstLightField, screenUv } from '../../lib/scenes/first-light.ts';
import { STEPPER } from '../../lib/scenes/sphere-stepper.ts';
import type { Vec2 } from '../../lib/vec.ts';

const DEFAULTS = { stepCost: false, field: 'true', ...STEPPER.march };
const DEFAULT_RAY = { originX: STEPPER.defaultRay.origin[0], originY: STEPPER.defaultRay.origin[1], angle: STEPPER.defaultRay.angle };

type Shared = { camera: Camera; pickedPixel: { uv: Vec2 } | null };

/** The shared view, the stepper's march and its slice note, once the frame after the last change has shown them. */
async function readShared(page: Page): Promise<{ camera: Camera; picked: Vec2 | null; stepper: MarchResult; plane: string; options: MarchOptions }> {
    await nextFrame(page);
    return page.evaluate(() => {
        const get = (name: string) => window.signedDistance.widgets.get(document.querySelector<HTMLElement>(`figure[data-widget="${name}"]`)!)! as unknown;
        const stepper = get('sphere-stepper') as { shared: Shared; march: { result: MarchResult }; marchOptions: MarchOptions };
        return {
            camera: stepper.shared.camera, picked: stepper.shared.pickedPixel?.uv ?? null, stepper: stepper.march.result, options: stepper.marchOptions,
            plane: document.querySelector('[data-widget="sphere-stepper"] .stepper-plane')?.textContent ?? '',
        };
    });
}

/** Puts the stepper back on the default ray in the horizontal slice, as a fresh page has it. */
function resetRay(page: Page, ray: Record<string, number> = {}): Promise<void> {
    return page.evaluate(({ ray }) => {
        const figure = document.querySelector<HTMLElement>('figure[data-widget="sphere-stepper"]')!;
        const stepper = window.signedDistance.widgets.get(figure)! as unknown as { shared: { levelPlane(r: unknown): void }; set(p: unknown): void };
        stepper.shared.levelPlane({ origin: [ray.originX, ray.originY], angle: ray.angle });
        stepper.set(ray);
    }, { ray: { ...DEFAULT_RAY, ...ray } });
}

function readStepperAngle(page: Page): Promise<number> {
    return page.evaluate(() => (window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="sphere-stepper"]')!)!.state as unknown as { angle: number }).angle);
}

function pick(page: Page, fragCoord: Vec2, resolution: Vec2): Promise<void> {
    return page.evaluate(({ fragCoord, resolution }) => {
        const figure = document.querySelector<HTMLElement>('figure[data-widget="first-light"]')!;
        (window.signedDistance.widgets.get(figure)! as unknown as { pickPixel(f: Vec2, r: Vec2): void }).pickPixel(fragCoord, resolution);
    }, { fragCoord, resolution });
}

/** The twin's march for every pixel centre of a width × height render. */
function twinMarches(camera: Camera, width: number, height: number, mode: FieldMode, options: MarchOptions): MarchResult[] {
    const map = firstLightField(mode);
    const marches: MarchResult[] = [];
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) marches.push(raymarch(map, camera.eye, cameraRay(camera, screenUv([x + 0.5, y + 0.5], [width, height])), options));
    }
    return marches;
}

/** GPU against twin: hits agree away from silhouettes (pixels whose four neighbours all share the twin's status). */
function compareHitMask(raw: RawPixels, twin: MarchResult[], epsilon: number) {
    const { width, height } = raw;
    const report = { compared: 0, masked: 0, hitDisagreements: 0, depthMismatches: 0, stepsOffByMoreThanOne: 0 };
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const i = y * width + x;
            const expected = twin[i];
            if (onBorder(width, height, x, y, (nx, ny) => twin[ny * width + nx].status !== expected.status)) {
                report.masked++;
                continue;
            }
            report.compared++;
            const [t, steps, status] = raw.data.slice(i * 4, i * 4 + 3);
            const agrees = marchAgreement(t, steps, status, expected, epsilon);
            if (!agrees.hit) report.hitDisagreements++;
            else if (expected.status === 'hit' && !agrees.depth) report.depthMismatches++;
            if (!agrees.steps) report.stepsOffByMoreThanOne++;
        }
    }
    return report;
}

const rawAt = (raw: RawPixels, x: number, y: number) => {
    const [t, steps, status] = raw.data.slice((y * raw.width + x) * 4, (y * raw.width + x) * 4 + 3);
    return { t, steps, status: MARCH_STATUS_BY_CODE[status] };
};

forEachBackend('first light', 'levels/3-march.html', (session) => {
    const cameras: [string, Record<string, number>][] = [
        ['the default camera', {}],
        ['a camera moved and turned by the stepper', { originX: -1.9, originY: 0.5, angle: -0.35 }],
    ];
    for (const [name, ray] of cameras) {
        test(`its hit mask agrees with the twin on ≥ 99.9 % of pixels away from silhouettes: ${name}`, async () => {
            await resetRay(session.page, ray);
            await setWidgetState(session.page, 'first-light', DEFAULTS);
            const { camera } = await readShared(session.page);
            const [width, height] = [200, 100];
            const raw = await renderRaw(session.page, 'first-light', width, height);
            const report = compareHitMask(raw, twinMarches(camera, width, height, 'true', STEPPER.march), STEPPER.march.epsilon);
            assert.ok(report.compared > 0.9 * width * height, JSON.stringify(report));
            assert.ok(report.hitDisagreements <= 0.001 * report.compared, JSON.stringify(report));
            assert.equal(report.depthMismatches, 0, JSON.stringify(report));
            assert.ok(report.stepsOffByMoreThanOne <= 0.001 * report.compared, JSON.stringify(report));
            assert.ok(raw.data.some((_, i) => i % 4 === 2 && raw.data[i] === 1), 'some pixel hits');
        });
    }

    test('the stepper’s count for its ray equals first light’s step count at the pixel whose ray it is', async () => {
        await resetRay(session.page);
        await setWidgetState(session.page, 'first-light', DEFAULTS);
        // An odd size puts a pixel centre exactly on the screen's centre, the stepper's own ray.
        const [width, height] = [161, 81];
        const raw = await renderRaw(session.page, 'first-light', width, height);
        const centre = await readShared(session.page);
        assert.equal(centre.picked, null);
        assert.equal(centre.stepper.steps, rawAt(raw, 80, 40).steps, 'the centre pixel');
        assert.equal(centre.stepper.status, rawAt(raw, 80, 40).status);
        const camera = centre.camera;
        const twin = twinMarches(camera, width, height, 'true', STEPPER.march);
        // Head-on, near an edge, in a weld, and in the open: pixels whose neighbours agree in the twin.
        const pixels: Vec2[] = [[80, 40], [100, 45], [60, 60], [120, 30], [20, 70], [45, 40], [132, 40]];
        for (const [x, y] of pixels) {
            await pick(session.page, [x + 0.5, y + 0.5], [width, height]);
            const shared = await readShared(session.page);
            assert.deepEqual(shared.camera, camera, 'picking a pixel leaves the camera where it was');
            const gpu = rawAt(raw, x, y);
            assert.equal(shared.stepper.steps, gpu.steps, `pixel (${x}, ${y}): stepper ${JSON.stringify(shared.stepper)}, first light ${JSON.stringify(gpu)}`);
            assert.equal(shared.stepper.status, gpu.status);
            assert.equal(shared.stepper.steps, twin[y * width + x].steps, 'the 2D march in the slice plane and the 3D march agree');
            if (y !== 40) assert.match(shared.plane, /tilted \d+\.\d°/);
        }
        const counts = pixels.map(([x, y]) => rawAt(raw, x, y).steps);
        assert.ok(Math.max(...counts) >= 3 * Math.min(...counts), `the pixels chosen span cheap and costly rays: ${counts}`);
    });

    test('the stepper marches first light’s field with its knobs: at picked hits, misses and out-of-steps pixels both give the same status, t and steps', async () => {
        const [width, height] = [81, 41];
        const seen = new Set<string>();
        for (const field of FIELD_MODES) {
            for (const maxSteps of [12, 40, 128]) {
                await resetRay(session.page);
                await setWidgetState(session.page, 'first-light', { ...DEFAULTS, field, maxSteps });
                const raw = await renderRaw(session.page, 'first-light', width, height);
                // Per status, the first pixels (every 7th column and row) whose four neighbours end the same way: no silhouette ties.
                const chosen = new Map<string, Vec2[]>();
                for (let y = 3; y < height - 3; y += 7) {
                    for (let x = 3; x < width - 3; x += 7) {
                        const here = rawAt(raw, x, y);
                        const steady = [[1, 0], [-1, 0], [0, 1], [0, -1]].every(([dx, dy]) => rawAt(raw, x + dx, y + dy).status === here.status);
                        const list = chosen.get(here.status) ?? [];
                        if (steady && list.length < 2) chosen.set(here.status, [...list, [x, y]]);
                    }
                }
                for (const [status, pixels] of chosen) {
                    for (const [x, y] of pixels) {
                        await pick(session.page, [x + 0.5, y + 0.5], [width, height]);
                        const shared = await readShared(session.page);
                        const gpu = rawAt(raw, x, y);
                        const where = `${field}, MAX_STEPS ${maxSteps}, pixel (${x}, ${y}): stepper ${JSON.stringify(shared.stepper)}, first light ${JSON.stringify(gpu)}`;
                        assert.equal(shared.options.maxSteps, maxSteps, 'the stepper took first light’s MAX_STEPS');
                        assert.equal(shared.stepper.status, status, where);
                        assert.equal(shared.stepper.steps, gpu.steps, where);
                        assert.ok(Math.abs(shared.stepper.t - gpu.t) <= 1e-4 * (1 + gpu.t), where);
                        seen.add(status);
                    }
                }
            }
        }
        assert.deepEqual([...seen].sort(), ['hit', 'miss', 'out-of-steps'], 'hits, misses and exhausted rays were all picked');
        // And the other way round: the stepper's knobs turn first light's.
        await setWidgetState(session.page, 'sphere-stepper', { field: 'timid', maxSteps: 30 });
        const firstLight = await session.page.evaluate(() => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="first-light"]')!;
            return (window.signedDistance.widgets.get(figure)! as unknown as { state: { field: string; maxSteps: number } }).state;
        });
        assert.equal(firstLight.field, 'timid');
        assert.equal(firstLight.maxSteps, 30);
        await setWidgetState(session.page, 'first-light', DEFAULTS);
    });

    behaviourTest(session, 'either figure’s permalink restores the view exactly: the picked pixel, the tilted slice, the camera and the pixels', async () => {
        const [width, height] = [81, 41];
        const view = async (page: Page) => ({ ...(await readShared(page)), firstLightPixels: (await renderRaw(page, 'first-light', width, height)).data, stepperPixels: (await renderRaw(page, 'sphere-stepper', 64, 32)).data });
        const linkOf = async (name: string) => {
            const before = session.page.url();
            await session.page.locator(`[data-widget="${name}"]`).getByRole('button', { name: 'Copy link' }).click();
            const url = session.page.url();
            await session.page.evaluate((href) => history.replaceState(null, '', href), before);
            return url;
        };
        await resetRay(session.page);
        await setWidgetState(session.page, 'first-light', { ...DEFAULTS, maxSteps: 60 });
        await pick(session.page, [60.5, 30.5], [width, height]);
        const picked = await view(session.page);
        assert.match(picked.plane, /tilted \d+\.\d°/);
        // Then the stepper turns the ray within the tilted slice: the pick is no longer shown, the slice stays.
        await setWidgetState(session.page, 'sphere-stepper', { angle: (await readStepperAngle(session.page)) + 0.05 });
        const moved = await view(session.page);
        assert.equal(moved.plane, picked.plane);
        // One page opens each link in turn, afresh; only the two figures that share the ray are looked at.
        let linked: { page: Page; problems: PageProblems } | null = null;
        for (const when of ['moved', 'picked'] as const) {
            // Picked again, now from the camera the moved ray gives.
            if (when === 'picked') await pick(session.page, [60.5, 30.5], [width, height]);
            const expected = when === 'moved' ? moved : await view(session.page);
            assert.equal(expected.picked === null, when === 'moved');
            for (const name of ['sphere-stepper', 'first-light']) {
                const url = await linkOf(name);
                assert.doesNotMatch(url, /e-\d/, `no number a hair from zero in ${url}`);
                if (linked) await reopen(linked.page, url);
                else linked = await openPage(session.browser, url);
                const { page, problems }: { page: Page; problems: PageProblems } = linked;
                for (const sharing of ['sphere-stepper', 'first-light']) await waitForWidget(page, widgetsOn('levels/3-march.html').indexOf(sharing));
                const reopened = await view(page);
                const where = `${when}, ${name}'s link ${url}`;
                // The link's fifteen digits put the slice back to float64 rounding: what the readouts show is exact.
                assert.equal(reopened.stepper.status, expected.stepper.status, where);
                assert.equal(reopened.stepper.steps, expected.stepper.steps, where);
                assert.ok(Math.abs(reopened.stepper.t - expected.stepper.t) <= 1e-9 * (1 + expected.stepper.t), `t = ${reopened.stepper.t}, was ${expected.stepper.t}: ${where}`);
                assert.equal(reopened.plane, expected.plane, where);
                assert.equal(reopened.picked === null, expected.picked === null, where);
                if (expected.picked) assert.ok(reopened.picked!.every((v, i) => Math.abs(v - expected.picked![i]) < 1e-12), `picked ${reopened.picked}: ${where}`);
                for (const i of [0, 1, 2]) {
                    assert.ok(Math.abs(reopened.camera.eye[i] - expected.camera.eye[i]) < 1e-12 && Math.abs(reopened.camera.forward[i] - expected.camera.forward[i]) < 1e-12, where);
                }
                assert.deepEqual(reopened.firstLightPixels, expected.firstLightPixels, `first light's pixels: ${where}`);
                assert.deepEqual(reopened.stepperPixels, expected.stepperPixels, `the stepper's pixels: ${where}`);
                assert.deepEqual(problems.console, [], where);
            }
        }
        await linked?.page.close();
    });

    behaviourTest(session, 'a click on a pixel puts its ray into the stepper, which shows the tilted slice', async () => {
        await resetRay(session.page);
        const canvas = session.page.locator('[data-widget="first-light"] .stage-canvas');
        await canvas.scrollIntoViewIfNeeded();
        const box = (await canvas.boundingBox())!;
        const size = await canvas.evaluate((c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height] as Vec2);
        // Whole-pixel session.page coordinates, as a mouse delivers them.
        const [clickX, clickY] = [Math.round(box.x + box.width * 0.4), Math.round(box.y + box.height * 0.3)];
        await session.page.mouse.click(clickX, clickY);
        const shared = await readShared(session.page);
        const [x, y] = [Math.floor(((clickX - box.x) / box.width) * size[0]), Math.floor(((clickY - box.y) / box.height) * size[1])];
        const expectedUv = screenUv([x + 0.5, size[1] - y - 0.5], size);
        assert.deepEqual(shared.picked, expectedUv);
        assert.match(shared.plane, /tilted \d+\.\d° from the horizontal/);
        const raw = await renderRaw(session.page, 'first-light', size[0], size[1]);
        assert.equal(shared.stepper.steps, rawAt(raw, x, size[1] - 1 - y).steps);
        assert.equal(await session.page.locator('[data-widget="sphere-stepper"] button', { hasText: 'Level the slice' }).isVisible(), true);
        await session.page.locator('[data-widget="sphere-stepper"] button', { hasText: 'Level the slice' }).click();
        assert.match((await readShared(session.page)).plane, /horizontal plane/);
    });

    behaviourTest(session, 'the keyboard picks pixels too: arrow keys move the ringed pixel from the centre', async () => {
        await resetRay(session.page);
        const canvas = session.page.locator('[data-widget="first-light"] .stage-canvas');
        await canvas.focus();
        await session.page.keyboard.press('ArrowUp');
        let shared = await readShared(session.page);
        assert.deepEqual(shared.picked, [0, 0.02]);
        await session.page.keyboard.press('Shift+ArrowLeft');
        shared = await readShared(session.page);
        assert.ok(Math.abs(shared.picked![0] + 0.1) < 1e-12 && Math.abs(shared.picked![1] - 0.02) < 1e-12, `picked ${shared.picked}`);
        assert.match(shared.plane, /tilted/);
        const expected = raymarch(firstLightField('true'), shared.camera.eye, cameraRay(shared.camera, shared.picked!), STEPPER.march);
        assert.equal(shared.stepper.steps, expected.steps);
        assert.equal(shared.stepper.status, expected.status);
    });

    test('the overestimating field opens holes well inside the true silhouette', async () => {
        await resetRay(session.page);
        await setWidgetState(session.page, 'first-light', { ...DEFAULTS, field: 'overestimate' });
        const { camera } = await readShared(session.page);
        const [width, height] = [200, 100];
        const raw = await renderRaw(session.page, 'first-light', width, height);
        const truth = twinMarches(camera, width, height, 'true', STEPPER.march);
        const deepInside = (x: number, y: number) => [-3, 0, 3].every((dx) => [-3, 0, 3].every((dy) => truth[(y + dy) * width + x + dx]?.status === 'hit'));
        let holes = 0;
        for (let y = 3; y < height - 3; y++) for (let x = 3; x < width - 3; x++) if (deepInside(x, y) && rawAt(raw, x, y).status === 'miss') holes++;
        assert.ok(holes > 100, `${holes} hole pixels`);
        const report = compareHitMask(raw, twinMarches(camera, width, height, 'overestimate', STEPPER.march), STEPPER.march.epsilon);
        assert.ok(report.hitDisagreements <= 0.001 * report.compared, `the twin predicts the holes: ${JSON.stringify(report)}`);
    });

    test('the timid bound runs out of steps at the edges, painted orange-red rather than black, and more steps heal them', async () => {
        await setWidgetState(session.page, 'first-light', { ...DEFAULTS, field: 'timid' });
        const [width, height] = [200, 100];
        const outOfSteps = (raw: RawPixels) => raw.data.filter((v, i) => i % 4 === 2 && v === 3).length;
        const raw = await renderRaw(session.page, 'first-light', width, height);
        const exhausted = outOfSteps(raw);
        assert.ok(exhausted > 0.05 * width * height, `${exhausted} pixels ran out of steps`);
        const colour = await renderWidget(session.page, 'first-light', width, height);
        let orange = 0;
        let exhaustedAwayFromMarker = 0;
        for (let y = 0; y < height; y++) {
            for (let x = 0; x < width; x++) {
                // The ring around the centre pixel (the stepper's ray) is drawn over the picture.
                if (rawAt(raw, x, y).status !== 'out-of-steps' || Math.hypot(x + 0.5 - width / 2, y + 0.5 - height / 2) < 14) continue;
                exhaustedAwayFromMarker++;
                const i = ((height - 1 - y) * width + x) * 4; // the colour image is top-down
                if (colour.data[i] === 255 && colour.data[i + 1] > 80 && colour.data[i + 1] < 105 && colour.data[i + 2] < 60) orange++;
            }
        }
        assert.equal(orange, exhaustedAwayFromMarker, 'every out-of-steps pixel is orange-red');
        await setWidgetState(session.page, 'first-light', { maxSteps: 256 });
        assert.ok(outOfSteps(await renderRaw(session.page, 'first-light', width, height)) < 0.25 * exhausted, 'MAX_STEPS = 256 heals most of the edge');
    });

    test('epsilon at its extremes: ε = 0.1 inflates the surface, ε = 1e-5 costs more steps per hit', async () => {
        const [width, height] = [200, 100];
        const summary = async (epsilon: number) => {
            await setWidgetState(session.page, 'first-light', { ...DEFAULTS, epsilon });
            const raw = await renderRaw(session.page, 'first-light', width, height);
            let hits = 0;
            let hitSteps = 0;
            for (let i = 0; i < width * height; i++) if (raw.data[i * 4 + 2] === 1) { hits++; hitSteps += raw.data[i * 4 + 1]; }
            return { hits, meanSteps: hitSteps / hits };
        };
        const loose = await summary(0.1);
        const usual = await summary(1e-3);
        const tight = await summary(1e-5);
        assert.ok(loose.hits > 1.2 * usual.hits, `inflated: ${loose.hits} vs ${usual.hits} hits`);
        assert.ok(tight.meanSteps > usual.meanSteps + 1, `tight ε: ${tight.meanSteps} vs ${usual.meanSteps} steps per hit`);
    });

    goldenTests(session, 'first-light', [
        ['default', DEFAULTS], ['step-cost', { ...DEFAULTS, stepCost: true }], ['overestimate', { ...DEFAULTS, field: 'overestimate' }], ['timid', { ...DEFAULTS, field: 'timid' }],
    ], () => resetRay(session.page));

    behaviourTest(session, 'its code panel shows the library’s raymarch loop, with the step-cost view compiled in only while it is on', async () => {
        const sourceNow = async (patch: Record<string, unknown>) => {
            await setWidgetState(session.page, 'first-light', { ...DEFAULTS, ...patch });
            return session.page.evaluate(async () => {
                await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
                const figure = document.querySelector<HTMLElement>('figure[data-widget="first-light"]')!;
                return window.signedDistance.widgets.get(figure)!.source?.source ?? '';
            });
        };
        const plain = await sourceNow({ maxSteps: 100 });
        assert.match(plain, /March raymarch\(vec3 ro, vec3 rd\)/);
        assert.match(plain, /#define MAX_STEPS 100\n#define SURFACE_EPSILON 0\.001\n#define FAR_LIMIT 8\.0\n/);
        assert.doesNotMatch(plain, /#define (STEP_COST_VIEW|FIELD_)/);
        const cost = await sourceNow({ stepCost: true });
        assert.match(cost, /#define STEP_COST_VIEW\n/);
        assert.match(await sourceNow({ field: 'timid' }), /#define FIELD_TIMID\n/);
        const panel = session.page.locator('[data-widget="first-light"] details.code-panel');
        await panel.locator('summary').click();
        // The panel fills itself on the toggle event, which the browser fires after the click returns.
        await panel.locator('.code-body', { hasText: 'March raymarch(vec3 ro, vec3 rd)' }).waitFor({ timeout: 5000 });
        await panel.locator('summary').click();
    });

    test('nothing reached the console', () => {
        assert.deepEqual(session.problems.console, []);
        assert.deepEqual(session.problems.foreignRequests, []);
    });
});
