// The domain-tricks figure on both back ends: the field and the shader's gradient length against the
// twin (gradientLength2 in float64), goldens with and without the gradient view, the orange the view
// shows exactly where the twin says the promise breaks, and the knobs by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { type Backend, nextFrame, reopen, waitForWidget } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { compareImages } from '../helpers/images.ts';
import { renderRaw, renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, twinImage, widgetSource, widgetState } from '../helpers/plane.ts';
import { DOMAIN, type TrickState, largestGradient, trickField, trickGradient, trickStillColor } from '../../lib/scenes/domain-tricks.ts';
import { planePoint } from '../../lib/plane.ts';
import { waveLipschitz } from '../../lib/ops.ts';

const WIDGET = 'domain-tricks';
const BASE: TrickState = { trick: 'repeat', shift: 0, offset: 0.6, amplitude: 0.25, divideByL: false };
const CASES: [string, Partial<TrickState>][] = [
    ['repeat, centred', {}],
    ['repeat, shifted', { shift: 0.25 }],
    ['mirror, crossing', { trick: 'mirror', offset: 0.2 }],
    ['wave', { trick: 'wave', amplitude: 0.3 }],
    ['wave divided by L', { trick: 'wave', amplitude: 0.3, divideByL: true }],
];

/** SwiftShader's sin is an approximation good to about 1e-5 of its result at the wave's arguments (up to ~10 rad). */
const FIELD_TOLERANCE: Record<Backend, number> = { llvmpipe: 5e-6, swiftshader: 1e-4 };

forEachBackend('domain tricks', 'levels/2-algebra.html', (session) => {
    for (const [name, patch] of CASES) {
        test(`${name}: the field and its gradient length match the float64 twin at pixel centres`, async () => {
            const state = { ...BASE, ...patch };
            await setWidgetState(session.page, WIDGET, state);
            const field = trickField(state);
            const [width, height] = [160, 80];
            const values = await compareChannel(session.page, WIDGET, width, height, 0, (c, res) => field(planePoint(c, res, DOMAIN.halfHeight)), 0.2);
            // Where the field jumps, a central difference straddling the jump depends on which side
            // each sample falls: the pixels next to one are masked.
            const gradients = await compareChannel(session.page, WIDGET, width, height, 1, (c, res) => trickGradient(state, c, res), 0.5);
            assert.ok(values.compared > 0.75 * width * height && values.worst < FIELD_TOLERANCE[session.backend], JSON.stringify(values));
            assert.ok(gradients.compared > 0.75 * width * height && gradients.worst < 2e-3, JSON.stringify(gradients));
        });
    }

    test('the GPU finds slopes above 1 exactly in the cases the twin calls broken', async () => {
        const steepest: Record<string, number> = {};
        for (const [name, patch] of CASES) {
            await setWidgetState(session.page, WIDGET, { ...BASE, ...patch });
            const raw = await renderRaw(session.page, WIDGET, 160, 80);
            steepest[name] = Math.max(...raw.data.filter((_, i) => i % 4 === 1));
        }
        assert.ok(steepest['repeat, centred'] < 1.01, JSON.stringify(steepest));
        assert.ok(steepest['mirror, crossing'] < 1.01, JSON.stringify(steepest));
        assert.ok(steepest['wave divided by L'] < 1.01, JSON.stringify(steepest));
        assert.ok(steepest['repeat, shifted'] > 3, JSON.stringify(steepest));
        assert.ok(steepest.wave > 1.4 && steepest.wave <= waveLipschitz(0.3, DOMAIN.waveFrequency) + 1e-3, JSON.stringify(steepest));
    });

    goldenTests(session, WIDGET, [
        ['default', { ...BASE, gradientView: false }],
        ['repeat-shifted-gradient', { ...BASE, shift: 0.25, gradientView: true }],
        ['mirror', { ...BASE, gradientView: false, trick: 'mirror', offset: 0.2 }],
        ['wave-gradient', { ...BASE, trick: 'wave', amplitude: 0.3, gradientView: true }],
    ]);

    test('the gradient view matches its float64 twin (the still shown without WebGL2)', async () => {
        const state = { ...BASE, trick: 'wave' as const, amplitude: 0.3 };
        await setWidgetState(session.page, WIDGET, { ...state, gradientView: true });
        const gpu = await renderWidget(session.page, WIDGET, 200, 100);
        const twin = twinImage(200, 100, (c, res) => trickStillColor(c, res, state, true));
        const result = compareImages(gpu, twin, { channel: 3, outlierShare: 0.01 });
        assert.ok(result.ok, result.message);
    });

    behaviourTest(session, 'the trick, its knob and the toggles are form controls, and the readout follows what they do to the promise', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const honesty = figure.locator('output').nth(1);
        assert.match(await honesty.textContent() ?? '', /^exact, L = 1/);
        assert.equal(await figure.getByLabel('amplitude of the wave').isVisible(), false);
        await figure.getByLabel('wave (sin)').check();
        const amplitude = figure.getByLabel('amplitude of the wave');
        assert.equal(await amplitude.isVisible(), true);
        assert.equal(await figure.getByLabel("the circle's offset from the centre of its cell").isVisible(), false);
        await nextFrame(session.page);
        assert.match(await honesty.textContent() ?? '', /^not a bound, L = 1\.62:.* 62 %/);
        await amplitude.focus();
        await session.page.keyboard.press('Home');
        await nextFrame(session.page);
        assert.match(await honesty.textContent() ?? '', /^exact, L = 1: no wave/);
        await session.page.keyboard.press('End');
        assert.equal((await widgetState(session.page, WIDGET)).amplitude, 0.5);
        await figure.getByLabel('divide by L').check();
        await nextFrame(session.page);
        assert.match(await honesty.textContent() ?? '', /^a bound, L = 1: .* 2\.41/);
        await figure.getByLabel('gradient length |∇f|').check();
        await session.page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
        assert.match(await widgetSource(session.page, WIDGET), /^#define GRADIENT_VIEW$/m);
        assert.match(await widgetSource(session.page, WIDGET), /float gradientLength2\(vec2 p, float h\)/);
    });

    test('the mirror readout follows what the picture holds as the offset is moved by keys, to its ends and through 0', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const honesty = figure.locator('output').nth(1);
        await figure.getByLabel('mirror (abs)').check();
        const offset = figure.getByLabel("the circle's distance from the mirror");
        await offset.focus();
        // Fine pixels (0.0075 field units), so the thinnest lens, 0.02 wide at offset −0.44, holds pixel centres.
        const insidePixels = async () => (await renderRaw(session.page, WIDGET, 640, 320)).data.filter((f, i) => i % 4 === 0 && f < 0).length;
        const press = async (key: string, times: number) => {
            for (let i = 0; i < times; i++) await session.page.keyboard.press(key);
        };
        await session.page.keyboard.press('Home');
        await nextFrame(session.page);
        assert.equal(await insidePixels(), 0);
        assert.match(await honesty.textContent() ?? '', /^nothing to draw/);
        await press('ArrowRight', 15);
        assert.equal((await widgetState(session.page, WIDGET)).offset, -0.45);
        assert.equal(await insidePixels(), 0);
        assert.match(await honesty.textContent() ?? '', /^nothing to draw/);
        await press('ArrowRight', 1);
        await nextFrame(session.page);
        const lens = await insidePixels();
        assert.ok(lens > 0, `${lens} pixels inside at ${JSON.stringify(await widgetState(session.page, WIDGET))}`);
        assert.match(await honesty.textContent() ?? '', /^a bound, L = 1: .*lens/);
        await press('ArrowRight', 44);
        assert.equal((await widgetState(session.page, WIDGET)).offset, 0);
        // Centred on the mirror, the folded field is the plain circle's: nothing changes.
        const plain = await compareChannel(session.page, WIDGET, 160, 80, 0, (c, res) => {
            const p = planePoint(c, res, DOMAIN.halfHeight);
            return Math.hypot(p[0], p[1] - 0.1) - DOMAIN.mirrorRadius;
        });
        assert.ok(plain.worst < 1e-5, JSON.stringify(plain));
        assert.match(await honesty.textContent() ?? '', /^exact, L = 1: the circle is centred on the mirror/);
        await session.page.keyboard.press('End');
        await nextFrame(session.page);
        assert.match(await honesty.textContent() ?? '', /^exact, L = 1: the circle keeps to its own side/);
    });

    behaviourTest(session, 'the largest |∇f| the readout gives is the twin\'s for the state on screen, once the frame showing it is drawn', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        await figure.getByLabel('wave (sin)').check();
        const amplitude = figure.getByLabel('amplitude of the wave');
        await amplitude.focus();
        for (const key of ['End', 'ArrowLeft', 'ArrowLeft']) await session.page.keyboard.press(key);
        const state = await widgetState(session.page, WIDGET) as TrickState;
        const expected = ` · largest |∇f| on screen ≈ ${largestGradient(state).toFixed(2)}`;
        await session.page.waitForFunction(([w, text]) => document.querySelectorAll(`[data-widget="${w}"] output`)[1]?.lastElementChild?.textContent === text, [WIDGET, expected] as const);
        assert.ok(largestGradient(state) > 1.5, `the wave at amplitude ${state.amplitude} should overestimate`);
    });

    behaviourTest(session, 'the centred repetition names the cell the point falls in, in plain words', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const honesty = session.page.locator(`[data-widget="${WIDGET}"] output`).nth(1);
        assert.match(await honesty.textContent() ?? '', /the one in the cell the point falls in/);
        assert.doesNotMatch(await honesty.textContent() ?? '', /own cell/);
    });

    behaviourTest(session, 'the figure keeps its height as the tricks and their readouts change, at desktop and phone width', async () => {
        // One page, loaded afresh at each width; only this figure is looked at.
        const page = await session.browser.newPage();
        for (const viewport of [{ width: 1100, height: 900 }, { width: 580, height: 900 }, { width: 390, height: 844 }]) {
            await page.setViewportSize(viewport);
            await reopen(page, `${session.site.url}levels/2-algebra.html`);
            await waitForWidget(page, WIDGET);
            const figure = page.locator(`[data-widget="${WIDGET}"]`);
            await figure.scrollIntoViewIfNeeded();
            const heights: number[] = [];
            const measure = async () => heights.push((await figure.boundingBox())!.height);
            await measure();
            for (const trick of ['mirror (abs)', 'wave (sin)', 'repeat (mod)']) {
                await figure.getByLabel(trick).check();
                await measure();
                const slider = figure.locator('input[type="range"]:visible');
                await slider.focus();
                for (const key of ['Home', 'End']) {
                    await page.keyboard.press(key);
                    await measure();
                }
            }
            // Sub-pixel differences come from rounding line boxes; a jump is a line or more.
            assert.ok(Math.max(...heights) - Math.min(...heights) < 1, `${viewport.width} px: heights ${heights}`);
        }
        await page.close();
    });
});
