// The reflections figure on both back ends: each bounce's evaluations counted on the GPU against the
// float64 twin at pixel centres, the colours against the twin, the traced sphere saving evaluations,
// the start offset's low end speckling the mirror, the readouts announced, goldens, and the code panel as compiled.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { nextFrame } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { pageFloats } from '../helpers/transfer.ts';
import { onBorder } from '../helpers/twin-compare.ts';
import { twinImage, widgetSource } from '../helpers/plane.ts';
import { renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { pixelChanged } from '../helpers/images.ts';
import { type ReflectionView, type Segment, reflectionsColor, traceBounces } from '../../lib/scenes/reflections.ts';
import { screenUv } from '../../lib/scenes/first-light.ts';

const PAGE = 'levels/5-worlds.html';
const DEFAULTS = { bounces: 2, offset: 2, traced: false };
const [WIDTH, HEIGHT] = [96, 48];

type Widget = { countEvaluations(traced: boolean): number[]; renderPixels(w: number, h: number, o: unknown): { data: Float32Array } };

function costOutput(page: Page, traced: boolean): Promise<number[]> {
    return pageFloats(page, ({ width, height, traced }) => {
        const widget = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="reflections"]')!)! as unknown as Widget;
        return widget.renderPixels(width, height, { float: true, defines: { COST_OUTPUT: true, SPHERE_TRACED: traced } }).data;
    }, { width: WIDTH, height: HEIGHT, traced });
}

function twinSegments(view: ReflectionView): Segment[][] {
    const rows: Segment[][] = [];
    for (let y = 0; y < HEIGHT; y++) for (let x = 0; x < WIDTH; x++) rows.push(traceBounces(screenUv([x + 0.5, y + 0.5], [WIDTH, HEIGHT]), view));
    return rows;
}

/** Pixels whose four neighbours meet the same surfaces, bounce by bounce, in the twin: silhouettes (and their mirror images) masked. */
function interior(segments: Segment[][]): number[] {
    const key = (i: number) => segments[i].map((s) => s.surface).join(',');
    const kept: number[] = [];
    for (let y = 1; y < HEIGHT - 1; y++) {
        for (let x = 1; x < WIDTH - 1; x++) {
            const i = y * WIDTH + x;
            if (!onBorder(WIDTH, HEIGHT, x, y, (nx, ny) => key(ny * WIDTH + nx) !== key(i))) kept.push(i);
        }
    }
    return kept;
}

forEachBackend('reflections', PAGE, (session) => {
    for (const traced of [false, true]) {
        test(`each bounce’s evaluations on the GPU equal the twin’s (± 1) away from silhouettes, sphere ${traced ? 'traced' : 'marched'}`, async () => {
            const view = { bounces: 3, offset: 2, traced };
            await setWidgetState(session.page, 'reflections', view);
            const gpu = await costOutput(session.page, traced);
            const twin = twinSegments(view);
            const kept = interior(twin);
            let off = 0;
            for (const i of kept) {
                for (let b = 0; b < 4; b++) if (Math.abs(gpu[i * 4 + b] - (twin[i][b]?.evaluations ?? 0)) > 1) off++;
            }
            assert.ok(kept.length > 0.7 * WIDTH * HEIGHT, `${kept.length} pixels compared`);
            assert.ok(off <= 0.01 * kept.length, `${off} counts off by more than one among ${kept.length} pixels`);
        });
    }

    test('the colours match the twin away from silhouettes', async () => {
        await setWidgetState(session.page, 'reflections', DEFAULTS);
        const image = await renderWidget(session.page, 'reflections', WIDTH, HEIGHT);
        const twin = twinImage(WIDTH, HEIGHT, (fragCoord, resolution) => reflectionsColor(screenUv(fragCoord, resolution), DEFAULTS));
        const kept = interior(twinSegments(DEFAULTS));
        let close = 0;
        for (const i of kept) {
            const j = ((HEIGHT - 1 - Math.floor(i / WIDTH)) * WIDTH + (i % WIDTH)) * 4; // the images are top-down
            if ([0, 1, 2].every((c) => Math.abs(image.data[j + c] - twin.data[j + c]) <= 3)) close++;
        }
        assert.ok(close >= 0.97 * kept.length, `${close} of ${kept.length} pixels within 3/255`);
    });

    test('every bounce adds evaluations, and tracing the sphere saves some on every bounce count', async () => {
        const totals: { marched: number; traced: number }[] = [];
        for (let bounces = 0; bounces <= 3; bounces++) {
            await setWidgetState(session.page, 'reflections', { ...DEFAULTS, bounces });
            totals.push(await session.page.evaluate(() => {
                const widget = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="reflections"]')!)! as unknown as Widget;
                const sum = (v: number[]) => v.reduce((a, b) => a + b, 0);
                return { marched: sum(widget.countEvaluations(false)), traced: sum(widget.countEvaluations(true)) };
            }));
        }
        for (let b = 1; b <= 3; b++) assert.ok(totals[b].marched > totals[b - 1].marched, JSON.stringify(totals));
        for (const t of totals) assert.ok(t.traced < t.marched, JSON.stringify(totals));
    });

    behaviourTest(session, 'the readouts announce the bounces’ cost and the saving once the knobs rest', async () => {
        const figure = session.page.locator('[data-widget="reflections"]');
        // The counts are made once the knobs rest: wait for the visible bars to show the GPU's counts for
        // the state just set (a hidden bar keeps its old number, so the bars' text alone may not change).
        const shows = async (patch: { bounces: number }) => {
            await setWidgetState(session.page, 'reflections', patch);
            const expected = await session.page.evaluate((bounces) => {
                const widget = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="reflections"]')!)! as unknown as Widget;
                return widget.countEvaluations(false).slice(0, bounces + 1).map((v) => v.toFixed(1)).join(' ');
            }, patch.bounces);
            await session.page.waitForFunction((expected) => Array.from(document.querySelectorAll('[data-widget="reflections"] .cost-bars-row:not([hidden]) .cost-bars-value'))
                .map((value) => value.textContent).join(' ') === expected, expected, { timeout: 10_000 });
        };
        await setWidgetState(session.page, 'reflections', { ...DEFAULTS, bounces: 1 });
        await shows({ bounces: 3 });
        const rows = await figure.locator('.cost-bars-row:not([hidden]) .cost-bars-value').allTextContents();
        assert.equal(rows.length, 4);
        const comparison = await figure.locator('output[aria-live="polite"]').textContent() ?? '';
        const match = /^([\d.]+) evaluations per pixel with the sphere marched, ([\d.]+) with it traced: (-?\d+)\u00a0% saved\.$/.exec(comparison);
        assert.ok(match, comparison);
        const sum = rows.map(Number).reduce((a, b) => a + b, 0);
        assert.ok(Math.abs(sum - Number(match[1])) < 0.3, `bars ${rows} against ${match[1]}`);
        assert.ok(Number(match[3]) > 0, comparison);
        await shows({ bounces: 0 });
        assert.equal((await figure.locator('.cost-bars-row:not([hidden])').count()), 1);
    });

    test('at the start offset\'s low end the mirror is speckled with self-hits across its face; the default shows none', async (t) => {
        const [width, height] = [WIDTH * 2, HEIGHT * 2];
        // The mirror sphere's pixels in the twin, away from its silhouette.
        const mirror: number[] = [];
        for (let y = 1; y < height - 1; y++) {
            for (let x = 1; x < width - 1; x++) {
                const surface = (px: number, py: number) => traceBounces(screenUv([px + 0.5, py + 0.5], [width, height]), { ...DEFAULTS, bounces: 0 })[0].surface;
                if (surface(x, y) === 4 && !onBorder(width, height, x, y, (nx, ny) => surface(nx, ny) !== 4)) mirror.push((height - 1 - y) * width + x); // images are top-down
            }
        }
        const changedShare = async (offset: number, pixels: number[]) => {
            await setWidgetState(session.page, 'reflections', { ...DEFAULTS, offset });
            const moved = await renderWidget(session.page, 'reflections', width, height);
            await setWidgetState(session.page, 'reflections', DEFAULTS);
            const reference = await renderWidget(session.page, 'reflections', width, height);
            return pixels.filter((i) => pixelChanged(moved, reference, i, 8)).length / pixels.length;
        };
        const all = [...Array(width * height).keys()];
        const shares = { low: await changedShare(0.01, mirror), speckled: await changedShare(0.8, mirror), safe: await changedShare(5, mirror), safeWhole: await changedShare(5, all) };
        t.diagnostic(JSON.stringify({ mirror: mirror.length, ...shares }));
        assert.ok(mirror.length > 0.03 * width * height, `${mirror.length} mirror pixels`);
        // Measured on both back ends: 98 % of the mirror at 0.01 ε·t, 66 % at 0.8; 0.8 % of it (0.2 % of the picture) between 2 and 5.
        assert.ok(shares.low > 0.9, `at 0.01 ε·t ${(100 * shares.low).toFixed(1)} % of the mirror changes`);
        assert.ok(shares.speckled > 0.3, `at 0.8 ε·t ${(100 * shares.speckled).toFixed(1)} % of the mirror changes`);
        assert.ok(shares.safe < 0.02 && shares.safeWhole < 0.005, `between two safe offsets ${(100 * shares.safe).toFixed(2)} % of the mirror and ${(100 * shares.safeWhole).toFixed(2)} % of the picture change`);
    });

    goldenTests(session, 'reflections', [
        ['default', DEFAULTS], ['no-bounce', { ...DEFAULTS, bounces: 0 }], ['traced-three-bounces', { ...DEFAULTS, traced: true, bounces: 3 }],
    ]);

    behaviourTest(session, 'its code panel shows the traced sphere compiled in only while it is on', async () => {
        // A figure off screen draws nothing, so its program is built once it is in view.
        await session.page.locator('[data-widget="reflections"]').scrollIntoViewIfNeeded();
        const sourceNow = async (traced: boolean) => {
            await setWidgetState(session.page, 'reflections', { ...DEFAULTS, traced });
            await session.page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
            return widgetSource(session.page, 'reflections');
        };
        assert.doesNotMatch(await sourceNow(false), /#define SPHERE_TRACED/);
        const traced = await sourceNow(true);
        assert.match(traced, /#define SPHERE_TRACED\n/);
        assert.match(traced, /float traceSphere\(vec3 ro, vec3 rd, vec3 centre, float radius, float tmin\)/);
    });

    behaviourTest(session, 'the bounce slider answers the keyboard', async () => {
        await setWidgetState(session.page, 'reflections', DEFAULTS);
        const slider = session.page.locator('[data-widget="reflections"] input[type="range"]').first();
        await slider.focus();
        await session.page.keyboard.press('ArrowRight');
        await nextFrame(session.page);
        assert.equal(await slider.getAttribute('aria-valuetext'), 'bounces = 3');
        await session.page.keyboard.press('Home');
        await nextFrame(session.page);
        assert.equal(await slider.getAttribute('aria-valuetext'), 'bounces = 0');
    });

    test('nothing reached the console', () => {
        assert.deepEqual(session.problems.console, []);
        assert.deepEqual(session.problems.foreignRequests, []);
    });
});
