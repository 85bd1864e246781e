// Level 4's renderer on both back ends: with every stage on it is the landing hero's picture; the
// early stages against the float64 twin at pixel centres; a golden per stage; the probe's marches
// equal the GPU's at picked pixels (hits and misses), and its evaluation counts the GPU's tally;
// only the stages on are compiled; probe by mouse, touch and keys; permalink, context loss, idle.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { nextFrame, openPage, waitForWidget } from '../helpers/browser.ts';
import { widgetsOn } from '../helpers/pages.ts';
import { GOLDEN_DIR, TOLERANCE, compareImages, pixelChanged, readPng } from '../helpers/images.ts';
import { renderRaw, renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { countDrawCalls, drawCallsDuring, loseAndRestore } from '../helpers/context-loss.ts';
import { type GoldenCase, behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { marchAgreement, onBorder } from '../helpers/twin-compare.ts';
import { STAGES, type Stage, withNeeds } from '../../lib/render/stages.ts';
import { type RenderKnobs, plainStageColor } from '../../lib/render/shading.ts';
import { type Probe, probePixel } from '../../lib/render/probe.ts';
import { HERO, heroMap, heroPixelRay } from '../../lib/scenes/hero.ts';
import { MARCH_STATUS_BY_CODE, raymarch } from '../../lib/march.ts';
import { calcNormal, lambert } from '../../lib/light.ts';
import { shadowAt, heroStageScene } from '../../lib/render/shading.ts';
import { along } from '../../lib/vec.ts';
import { countCompiles } from '../helpers/compile-count.ts';

const PAGE = 'levels/4-light.html';
const ALL = Object.fromEntries(STAGES.map((s) => [s, true]));
const NONE = Object.fromEntries(STAGES.map((s) => [s, false]));
const DEFAULT_KNOBS = { penumbra: 'classic', k: 10, shadowSteps: 48, shadowOffset: 1, costView: false };

type RendererView = { state: Record<string, unknown>; probe: Probe; probeTarget: { fragCoord: [number, number]; resolution: [number, number] }; source: string };

/** The widget's state and probe, once the frame after the last change has shown it (the probe is marched there). */
async function view(page: Page): Promise<RendererView> {
    await nextFrame(page);
    return page.evaluate(() => {
        const figure = document.querySelector<HTMLElement>('figure[data-widget="renderer"]')!;
        const widget = window.signedDistance.widgets.get(figure) as unknown as RendererView & { source: { source: string } };
        return { state: { ...widget.state }, probe: widget.probe, probeTarget: widget.probeTarget, source: widget.source?.source ?? '' };
    });
}

/** Renders one pixel of a debug output on a float target of this size and returns its four channels (GL rows, bottom-up). */
function rawPixelWith(page: Page, width: number, height: number, pixel: [number, number], defines: Record<string, boolean>): Promise<number[]> {
    return page.evaluate(({ width, height, pixel, defines }) => {
        const figure = document.querySelector<HTMLElement>('figure[data-widget="renderer"]')!;
        const { data } = window.signedDistance.widgets.get(figure)!.renderPixels(width, height, { float: true, defines, only: pixel });
        const i = (pixel[1] * width + pixel[0]) * 4;
        return Array.from(data.slice(i, i + 4));
    }, { width, height, pixel, defines });
}

/** The renderer's switches for these stages and everything they need. */
function switchesFor(stages: Stage[]): Record<string, boolean> {
    return { ...NONE, ...Object.fromEntries([...withNeeds(stages)].map((s) => [s, true])) };
}

function knobsOf(stages: Stage[], patch: Partial<RenderKnobs> = {}): RenderKnobs {
    return { stages: new Set(stages), penumbra: 'classic', k: 10, shadowSteps: 48, shadowOffset: 1, ...patch };
}

/** Stage i's golden: the silhouette and the first i stages on, at the default knobs. */
const STAGE_GOLDENS: GoldenCase[] = [...Array(STAGES.length + 1).keys()].map((i) => [
    `${i}-${i === 0 ? 'silhouette' : STAGES[i - 1]}`,
    { ...NONE, ...DEFAULT_KNOBS, ...Object.fromEntries(STAGES.slice(0, i).map((s) => [s, true])) },
    [192, 96],
]);

forEachBackend('the renderer', PAGE, (session) => {
    const { backend } = session;
    let page: Page;
    before(async () => {
        page = session.page;
        await page.locator('#renderer').scrollIntoViewIfNeeded();
    });

    test('it is ready, with no console problems of its own', async () => {
        assert.equal(await page.locator('#renderer').getAttribute('data-state'), 'ready');
        assert.deepEqual(session.problems.console, []);
        assert.deepEqual(session.problems.foreignRequests, []);
    });

    test('with every stage on at the hero\'s still moment it is the hero\'s picture', async () => {
        await setWidgetState(page, 'renderer', { ...ALL, ...DEFAULT_KNOBS });
        const image = await renderWidget(page, 'renderer', 384, 192);
        const hero = readPng(join(GOLDEN_DIR, 'hero-still.png'));
        const comparison = compareImages(image, hero, TOLERANCE[backend]);
        assert.ok(comparison.ok, comparison.message);
    });

    const twinCases: [string, Stage[], Partial<RenderKnobs>][] = [
        ['silhouette', [], {}],
        ['normals', ['normals'], {}],
        ['Lambert, tone map', ['lambert', 'toneMap'], {}],
        ['hard shadow', ['hardShadow', 'toneMap'], {}],
        ['soft shadow, classic', ['softShadow', 'toneMap'], {}],
        ['soft shadow, improved, k = 32', ['softShadow', 'toneMap'], { penumbra: 'improved', k: 32 }],
        ['occlusion, sky and fog', ['softShadow', 'occlusion', 'skyFog', 'toneMap'], {}],
    ];
    for (const [name, stages, patch] of twinCases) {
        test(`${name}: matches the float64 twin at pixel centres`, async (t) => {
            const [width, height] = [120, 60];
            const knobs = knobsOf(stages, patch);
            await setWidgetState(page, 'renderer', { ...switchesFor(stages), ...DEFAULT_KNOBS, ...patch });
            const image = await renderWidget(page, 'renderer', width, height);
            const map = heroMap(HERO.stillTime);
            const status = (x: number, y: number) => raymarch(map, heroPixelRay([x + 0.5, y + 0.5], [width, height]).ro, heroPixelRay([x + 0.5, y + 0.5], [width, height]).rd, HERO.march).status;
            let compared = 0, off = 0, worst = 0;
            for (let y = 1; y < height - 1; y++) {
                for (let x = 1; x < width - 1; x++) {
                    const own = status(x, y);
                    if (onBorder(width, height, x, y, (nx, ny) => status(nx, ny) !== own)) continue;
                    compared++;
                    const expected = plainStageColor([x + 0.5, y + 0.5], [width, height], knobs);
                    const row = height - 1 - y; // the image is top-down
                    const error = Math.max(...expected.map((c, i) => Math.abs(image.data[(row * width + x) * 4 + i] / 255 - Math.min(1, Math.max(0, c)))));
                    worst = Math.max(worst, error);
                    if (error > 3 / 255) off++;
                }
            }
            t.diagnostic(JSON.stringify({ compared, off, worst }));
            assert.ok(compared > 0.8 * width * height);
            assert.ok(off <= 0.01 * compared, `${off} of ${compared} pixels off by more than 3/255 (worst ${worst})`);
        });
    }

    test('each stage switched on in order changes a visible share of the picture', async (t) => {
        const [width, height] = [192, 96];
        // The least share of the picture's pixels each stage changes by more than 8/255 (measured on both
        // back ends, sky included: normals, Lambert and materials 62 %, hard shadow 3.1 %, soft shadow 0.9 %,
        // occlusion 4.9 %, reflection 0.7 %, sky and fog 45 %, tone map 5.2 %).
        const least: Record<Stage, number> = { normals: 0.5, lambert: 0.5, hardShadow: 0.02, softShadow: 0.005, occlusion: 0.03, materials: 0.5, reflection: 0.004, skyFog: 0.3, toneMap: 0.03 };
        let before = await (async () => {
            await setWidgetState(page, 'renderer', { ...NONE, ...DEFAULT_KNOBS });
            return renderWidget(page, 'renderer', width, height);
        })();
        const shares: Record<string, number> = {};
        for (let i = 0; i < STAGES.length; i++) {
            await setWidgetState(page, 'renderer', { ...NONE, ...DEFAULT_KNOBS, ...Object.fromEntries(STAGES.slice(0, i + 1).map((s) => [s, true])) });
            const after = await renderWidget(page, 'renderer', width, height);
            let changed = 0;
            for (let j = 0; j < width * height; j++) if (pixelChanged(before, after, j, 8)) changed++;
            shares[STAGES[i]] = changed / (width * height);
            before = after;
        }
        t.diagnostic(JSON.stringify(shares));
        for (const stage of STAGES) assert.ok(shares[stage] > least[stage], `${stage} changes ${(100 * shares[stage]).toFixed(1)} % of the pixels: ${JSON.stringify(shares)}`);
    });

    test('at the start offset\'s low end the hard shadow darkens most lit pixels with acne; at the default none', async (t) => {
        const [width, height] = [192, 96];
        const scene = heroStageScene();
        const knobs = knobsOf(['hardShadow']);
        // Lit in the twin at the default offset: hit, facing the sun and not in a shadow.
        const lit: number[] = [];
        for (let y = 0; y < height; y++) {
            for (let x = 0; x < width; x++) {
                const { ro, rd } = heroPixelRay([x + 0.5, y + 0.5], [width, height]);
                const march = raymarch(scene.map, ro, rd, scene.march);
                if (march.status !== 'hit') continue;
                const p = along(ro, rd, march.t);
                const n = calcNormal(scene.map, p, march.t);
                if (lambert(n, HERO.sunDirection) > 0.05 && shadowAt(scene, p, n, march.t, knobs) === 1) lit.push(y * width + x);
            }
        }
        const darkShare = async (shadowOffset: number) => {
            await setWidgetState(page, 'renderer', { ...switchesFor(['hardShadow']), ...DEFAULT_KNOBS, shadowOffset });
            const raw = await renderRaw(page, 'renderer', width, height);
            return lit.filter((i) => raw.data[i * 4 + 3] < 0.5).length / lit.length;
        };
        const shares = { low: await darkShare(0.01), 0.05: await darkShare(0.05), 0.3: await darkShare(0.3), default: await darkShare(1) };
        t.diagnostic(JSON.stringify({ lit: lit.length, ...shares }));
        assert.ok(lit.length > 0.2 * width * height, `${lit.length} lit pixels`);
        // Measured on both back ends: all of them at 0.01×, 92 % at 0.05×, none at 0.3× and at the default 1×.
        assert.ok(shares.low > 0.99 && shares[0.05] > 0.8, `at 0.01× ${(100 * shares.low).toFixed(1)} % and at 0.05× ${(100 * shares[0.05]).toFixed(1)} % of the lit pixels are dark`);
        assert.ok(shares[0.3] < 0.002 && shares.default < 0.002, `at 0.3× ${(100 * shares[0.3]).toFixed(2)} % and at 1× ${(100 * shares.default).toFixed(2)} % of the lit pixels are dark`);
    });

    goldenTests(session, 'renderer', [...STAGE_GOLDENS, ['cost-view', { ...ALL, ...DEFAULT_KNOBS, costView: true }, [192, 96]]]);

    // Picked pixels in screen coordinates: the penumbra on the floor, a shape, the sky (a miss), the far floor.
    const picks: [number, number][] = [[0.34, -0.54], [0.05, 0.2], [-1.5, 0.8], [1.2, -0.2], [-0.6, -0.75]];
    for (const penumbra of ['classic', 'improved'] as const) {
        test(`the probe's t, steps, shadow and occlusion equal the GPU's at picked pixels (${penumbra} penumbra)`, async () => {
            let misses = 0;
            for (const [probeX, probeY] of picks) {
                await setWidgetState(page, 'renderer', { ...switchesFor(['softShadow', 'occlusion']), ...DEFAULT_KNOBS, penumbra, k: 16, probeX, probeY });
                const { probe, probeTarget } = await view(page);
                const [width, height] = probeTarget.resolution;
                const [fx, fy] = probeTarget.fragCoord;
                const pixel: [number, number] = [fx - 0.5, fy - 0.5];
                const [t, steps, status, shadow] = await rawPixelWith(page, width, height, pixel, { RAW_OUTPUT: true });
                const occlusion = (await rawPixelWith(page, width, height, pixel, { RAW_OUTPUT: true, OCCLUSION_OUTPUT: true }))[3];
                const counts = await rawPixelWith(page, width, height, pixel, { COST_OUTPUT: true });
                const where = `(${probeX}, ${probeY})`;
                const agreement = marchAgreement(t, steps, status, probe.march, HERO.march.epsilon);
                assert.ok(agreement.status, `${where}: status ${MARCH_STATUS_BY_CODE[status]} vs ${probe.march.status}`);
                assert.equal(steps, probe.march.steps, where);
                assert.equal(counts[0], probe.march.steps, `${where}: the primary march's evaluations`);
                if (!probe.hit) {
                    misses++;
                    assert.deepEqual([...counts.slice(1)], [0, 0, 0], where);
                    continue;
                }
                assert.ok(agreement.depth, `${where}: t ${t} vs ${probe.march.t}`);
                assert.ok(Math.abs(shadow - probe.hit.shadow!.value) < 0.02, `${where}: shadow ${shadow} vs ${probe.hit.shadow!.value}`);
                assert.ok(Math.abs(occlusion - probe.hit.occlusion!) < 0.01, `${where}: occlusion ${occlusion} vs ${probe.hit.occlusion}`);
                const sunFacing = probe.hit.n[0] * HERO.sunDirection[0] + probe.hit.n[1] * HERO.sunDirection[1] + probe.hit.n[2] * HERO.sunDirection[2] > 0;
                assert.deepEqual([...counts.slice(1)], [4, sunFacing ? probe.hit.shadow!.visits.length : 0, 5], `${where}: normal, shadow and occlusion evaluations`);
            }
            assert.equal(misses, 1, 'one picked pixel is sky');
            // The twin in the page is the twin here: the probe is what lib/render/probe.ts says.
            const { probe, probeTarget } = await view(page);
            assert.deepEqual(probe.march, probePixel(probeTarget.fragCoord, probeTarget.resolution, knobsOf(['softShadow', 'occlusion'], { penumbra, k: 16 })).march);
        });
    }

    behaviourTest(session, 'only the stages on are compiled: the panel\'s line count grows as they are switched on', async () => {
        const lines: number[] = [];
        for (let i = 0; i <= STAGES.length; i++) {
            await setWidgetState(page, 'renderer', { ...NONE, ...DEFAULT_KNOBS, ...Object.fromEntries(STAGES.slice(0, i).map((s) => [s, true])) });
            await page.waitForFunction((i) => {
                const figure = document.querySelector<HTMLElement>('figure[data-widget="renderer"]')!;
                const source = window.signedDistance.widgets.get(figure)!.source?.source ?? '';
                return (source.match(/#define STAGE_/g) ?? []).length === i;
            }, i);
            const note = await page.locator('#renderer .code-summary-note').textContent() ?? '';
            lines.push(Number(/(\d+) lines/.exec(note)?.[1]));
            const { source } = await view(page);
            if (i < 4) assert.ok(!source.includes('softShadow('), `stage ${i}: the soft shadow is compiled in`);
            if (i < 5) assert.ok(!source.includes('ambientOcclusion('), `stage ${i}: occlusion is compiled in`);
        }
        for (let i = 1; i < lines.length; i++) assert.ok(lines[i] > lines[i - 1], `line counts ${lines}`);
    });

    behaviourTest(session, 'moving k and the probe compiles no program: the stages\' program is found again', async () => {
        await setWidgetState(page, 'renderer', { ...switchesFor(['softShadow']), ...DEFAULT_KNOBS });
        const frames = () => page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(done, 100)))));
        await frames();
        const compiles = await countCompiles(page);
        await page.locator('#renderer input[type=range]').first().focus();
        for (let i = 0; i < 3; i++) {
            await page.keyboard.press('ArrowRight');
            await frames();
        }
        await page.locator('#renderer .stage').focus();
        await page.keyboard.press('ArrowLeft');
        await frames();
        assert.equal(await compiles(), 0);
    });

    behaviourTest(session, 'the evaluation count waits for the picture: none while k moves, one at rest, and the bar shows it', async () => {
        await setWidgetState(page, 'renderer', { ...NONE, ...DEFAULT_KNOBS, normals: true, lambert: true, hardShadow: true, softShadow: true });
        await page.evaluate(() => new Promise((done) => setTimeout(done, 400))); // the state's own count and rest pass
        await page.evaluate(() => {
            const widget = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="renderer"]')!)!;
            const hooks = widget as unknown as { frame: (...args: unknown[]) => void; events: string[]; lastTotal: number };
            hooks.events = [];
            const frame = hooks.frame.bind(widget);
            hooks.frame = (...args) => (hooks.events.push('frame'), frame(...args));
            const renderPixels = widget.renderPixels.bind(widget);
            widget.renderPixels = (...args) => {
                hooks.events.push('count');
                const readback = renderPixels(...args);
                hooks.lastTotal = Array.from(readback.data).reduce((sum, x) => sum + x, 0) / (readback.width * readback.height);
                return readback;
            };
        });
        // Four moves of the slider a frame apart, as a hand drags it: each comes well within the governor's rest of the last,
        // however slow the page's round trips to the test are.
        await page.getByRole('slider', { name: /hardness/ }).evaluate(async (slider: HTMLInputElement) => {
            for (let i = 0; i < 4; i++) {
                slider.stepUp();
                slider.dispatchEvent(new Event('input', { bubbles: true }));
                await new Promise((resolve) => requestAnimationFrame(resolve));
            }
        });
        await page.waitForFunction(() => (window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="renderer"]')!) as unknown as { events: string[] }).events.includes('count'));
        await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => setTimeout(done, 50))));
        const { events, lastTotal, key } = await page.evaluate(() => {
            const hooks = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="renderer"]')!) as unknown as { events: string[]; lastTotal: number };
            return { events: hooks.events, lastTotal: hooks.lastTotal, key: document.querySelector('#renderer .cost-bar-key')?.textContent ?? '' };
        });
        assert.equal(events[0], 'frame', `the first press is drawn before anything is counted: ${events.join(' ')}`);
        assert.equal(events.filter((e) => e === 'count').length, 1, `one count, at rest: ${events.join(' ')}`);
        assert.equal(events.at(-1), 'count', `the count comes after the last frame and asks for none of its own: ${events.join(' ')}`);
        assert.equal(key.split(' per pixel')[0], lastTotal.toFixed(1), 'the bar shows the count made at rest');
    });

    behaviourTest(session, 'the probe follows a click, a finger and the arrow keys, and says what it found', async () => {
        await setWidgetState(page, 'renderer', { ...switchesFor(['softShadow']), ...DEFAULT_KNOBS, probeX: 0, probeY: 0 });
        const stage = page.locator('#renderer .stage');
        const box = (await stage.boundingBox())!;
        const expected = (x: number, y: number) => [(2 * x - box.width) / box.height, (box.height - 2 * y) / box.height];
        await stage.click({ position: { x: box.width * 0.7, y: box.height * 0.8 } });
        let state = (await view(page)).state;
        const [ex, ey] = expected(box.width * 0.7, box.height * 0.8);
        assert.ok(Math.abs((state.probeX as number) - ex) < 2e-3 && Math.abs((state.probeY as number) - ey) < 2e-3, JSON.stringify(state));
        const session = await page.context().newCDPSession(page);
        const touch = { x: box.x + box.width * 0.3, y: box.y + box.height * 0.6 };
        await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [touch] });
        await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
        await session.detach();
        state = (await view(page)).state;
        const [tx, ty] = expected(box.width * 0.3, box.height * 0.6);
        assert.ok(Math.abs((state.probeX as number) - tx) < 2e-3 && Math.abs((state.probeY as number) - ty) < 2e-3, JSON.stringify(state));
        await stage.focus();
        await page.keyboard.press('ArrowRight');
        await page.keyboard.press('Shift+ArrowUp');
        state = (await view(page)).state;
        assert.ok(Math.abs((state.probeX as number) - (tx + 0.02)) < 2e-3 && Math.abs((state.probeY as number) - (ty + 0.1)) < 2e-3, JSON.stringify(state));
        assert.match(await page.locator('#renderer .probe-readout').textContent() ?? '', /Hit at t = [\d.]+ after \d+ steps\. Shadow march: \d+ steps/);
        assert.equal(await page.locator('#renderer .probe-readout').getAttribute('aria-live'), 'polite');
    });

    behaviourTest(session, 'its saved picture carries the probe ring where the screen shows it', async () => {
        await setWidgetState(page, 'renderer', { ...NONE, ...DEFAULT_KNOBS, probeX: 0.3, probeY: -0.4 });
        await nextFrame(page); // the frame that shows the change moves the ring
        const ring = await page.evaluate(() => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="renderer"]')!;
            const canvas = figure.querySelector('canvas.stage-canvas')!.getBoundingClientRect();
            const circle = figure.querySelector('circle')!.getBoundingClientRect();
            // Where the ring's stroke crosses the row through its centre, and the centre, in CSS pixels over the canvas.
            const y = circle.top + circle.height / 2 - canvas.top;
            return { edge: [circle.left - canvas.left, y], centre: [circle.left + circle.width / 2 - canvas.left, y] };
        });
        const greenAt = await page.evaluate(({ edge, centre }) => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="renderer"]')!;
            let result: boolean[] = [];
            window.signedDistance.widgets.get(figure)!.snapshot((picture) => {
                const scale = picture.width / figure.querySelector('canvas.stage-canvas')!.clientWidth;
                const context = picture.getContext('2d')!;
                const green = ([x, y]: number[]) => {
                    const [r, g, b] = context.getImageData(Math.round(x * scale), Math.round(y * scale), 1, 1).data;
                    return g > 180 && g > r + 60 && g > b + 40;
                };
                result = [green(edge), green(centre)];
            });
            return result;
        }, ring);
        assert.deepEqual(greenAt, [true, false], 'the ring on its edge, the picture in its middle');
    });

    behaviourTest(session, 'every stage switch is a labelled checkbox the keyboard can flip; a stage brings what it needs, and one whose need is switched off waits for it', async () => {
        await setWidgetState(page, 'renderer', { ...NONE, ...DEFAULT_KNOBS });
        const soft = page.getByRole('checkbox', { name: 'soft shadow' });
        await soft.focus();
        await page.keyboard.press('Space');
        const { state } = await view(page);
        assert.deepEqual(STAGES.filter((s) => state[s]), ['normals', 'lambert', 'hardShadow', 'softShadow']);
        await page.getByRole('checkbox', { name: 'Lambert light' }).uncheck();
        const after = (await view(page)).state;
        assert.deepEqual(STAGES.filter((s) => after[s]), ['normals', 'hardShadow', 'softShadow'], 'the stages that need Lambert stay switched on');
        assert.equal(await page.getByRole('checkbox', { name: 'soft shadow (waits for Lambert light)' }).isChecked(), true);
        assert.match(await page.locator('#renderer .stage-list li.waiting').first().textContent() ?? '', /hard shadow \(waits for Lambert light\)/);
        assert.equal(await page.locator('#renderer .stage-list li.waiting').count(), 2);
        await page.getByRole('button', { name: 'Next stage ▸' }).click();
        const again = (await view(page)).state;
        assert.deepEqual(STAGES.filter((s) => again[s]), ['normals', 'lambert', 'hardShadow', 'softShadow'], 'Lambert back brings them back');
        assert.equal(await page.locator('#renderer .stage-list li.waiting').count(), 0);
        assert.match(await page.locator('#renderer .cost-bar-key').textContent() ?? '', /per pixel/);
    });

    behaviourTest(session, 'the log-scaled knobs reach their ends exactly: k from 2 to 128, the start offset from 0.01× to 4×', async () => {
        await setWidgetState(page, 'renderer', { ...switchesFor(['softShadow']), ...DEFAULT_KNOBS });
        const ends: number[] = [];
        for (const [name, key] of [[/hardness/, 'k'], [/start offset/, 'shadowOffset']] as const) {
            const slider = page.getByRole('slider', { name });
            await slider.focus();
            for (const press of ['End', 'Home']) {
                await page.keyboard.press(press);
                ends.push((await view(page)).state[key] as number);
            }
        }
        assert.deepEqual(ends, [128, 2, 4, 0.01]);
        assert.equal(await page.getByRole('slider', { name: /hardness/ }).getAttribute('aria-valuetext'), 'k = 2.0');
    });

    behaviourTest(session, 'a permalink restores the stages, k, the penumbra and the probed pixel; garbage gives defaults', async () => {
        const { page: linked, problems } = await openPage(session.browser, `${session.site.url}${PAGE}#renderer?normals=1&lambert=1&hardShadow=1&softShadow=1&k=32&penumbra=improved&probeX=0.1&probeY=-0.25`);
        // Only the renderer reads this link and is looked at.
        await waitForWidget(linked, widgetsOn(PAGE).indexOf('renderer'));
        const { state } = await view(linked);
        assert.deepEqual([STAGES.filter((s) => state[s]), state.k, state.penumbra, state.probeX, state.probeY], [['normals', 'lambert', 'hardShadow', 'softShadow'], 32, 'improved', 0.1, -0.25]);
        await linked.goto(`${session.site.url}${PAGE}#renderer?k=NaN&probeX=1e300&penumbra=<b>&shadowSteps=-4`);
        await linked.reload();
        await waitForWidget(linked, widgetsOn(PAGE).indexOf('renderer'));
        const garbage = (await view(linked)).state;
        assert.deepEqual([garbage.k, garbage.probeX, garbage.penumbra, garbage.shadowSteps], [10, 2.5, 'classic', 4]);
        assert.deepEqual(problems.console, []);
        await linked.close();
    });

    behaviourTest(session, 'a picked pixel a hair from the centre is written as zero in the permalink', async () => {
        await setWidgetState(page, 'renderer', { ...NONE, ...DEFAULT_KNOBS, probeX: 0.3, probeY: -0.4 });
        const stage = page.locator('#renderer .stage');
        const box = (await stage.boundingBox())!;
        await stage.click({ position: { x: box.width / 2 + 1e-3, y: box.height / 2 } });
        await page.locator('#renderer .action-button', { hasText: 'Copy link' }).click();
        assert.match(new URL(page.url()).hash, /probeX=0(&|$)|^(?!.*probeX)/);
        assert.doesNotMatch(page.url(), /e-\d/);
    });

    behaviourTest(session, 'a lost context comes back with the same pixels; nothing draws while idle', async () => {
        await setWidgetState(page, 'renderer', { ...ALL, ...DEFAULT_KNOBS, k: 24 });
        const before = await renderWidget(page, 'renderer', 96, 48);
        await loseAndRestore(page, '#renderer');
        assert.deepEqual((await renderWidget(page, 'renderer', 96, 48)).data, before.data);
        await page.evaluate(countDrawCalls);
        await page.waitForTimeout(500);
        assert.equal(await drawCallsDuring(page, 1000), 0);
    });
});
