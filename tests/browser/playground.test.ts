// The playground on both back ends, driven as a reader would: typing changes the picture (the
// sphere's silhouette and its colours with each set of Level 4's stages against the float64 twin), an error shows on its line while the picture stays,
// a loop that never ends is cut by the budget while a fractal's is not, errors and helpers in the
// reader's terms, an annotated uniform becomes a slider that redraws without compiling, code that
// reads u_time plays, pauses and follows its time slider, the wheel and keys zoom, the palette
// types a call, a reader's albedo(p) colours the materials stage, the field check flags a field that grows three times faster than distance and names
// fields that are no distance, "Start from" keeps the reader's code, a link round-trips and wins over
// stored code, hostile links change nothing, a lost context is recovered from without rerunning the
// code that lost it, the exports, the keyboard, the layout at 1280 and 390 px, and no console error.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Browser, Page } from 'playwright-core';
import { forEachBackend, behaviourTest } from '../helpers/suite.ts';
import { onBorder } from '../helpers/twin-compare.ts';
import { openPage, reopen } from '../helpers/browser.ts';
import { pinholeRay } from '../../lib/camera.ts';
import { raymarch } from '../../lib/march.ts';
import { orbitEye } from '../../lib/scenes/fractals.ts';
import { PLAYGROUND, PLAYGROUND_SCHEMA } from '../../lib/playground/schema.ts';
import { PRESETS } from '../../lib/playground/presets.ts';
import { PALETTE } from '../../lib/playground/palette.ts';
import { type Vec3, length, scale } from '../../lib/vec.ts';
import type { Rgb } from '../../lib/color.ts';
import { playgroundPixel } from '../../lib/playground/render.ts';
import { STAGES, type Stage } from '../../lib/render/stages.ts';
import { renderWidget } from '../helpers/widgets.ts';
import { countCompiles } from '../helpers/compile-count.ts';

const PAGE = 'levels/5-worlds.html';
const FIG = 'figure[data-widget="playground"]';
const [W, H] = [48, 24];
const camera = { yaw: PLAYGROUND_SCHEMA.yaw.default, pitch: PLAYGROUND_SCHEMA.pitch.default, distance: PLAYGROUND_SCHEMA.distance.default };

type Shown = { running: { source: string }; guard: { blocked: string | null }; state: Record<string, unknown>; renderPixels(w: number, h: number, o: object): { data: ArrayLike<number> } };

const running = (page: Page) => page.locator(FIG).evaluate((f) => (window.signedDistance.widgets.get(f as HTMLElement) as unknown as Shown).running.source);
const waitRunning = (page: Page, source: string) => page.waitForFunction(
    // The widget may not be made yet on a page just opened.
    (text) => (window.signedDistance?.widgets.get(document.querySelector('figure[data-widget="playground"]')!) as unknown as Shown | undefined)?.running.source === text, source, { timeout: 20_000 });

/** Replaces the editor's text as a reader pasting it would. */
async function typeSource(page: Page, text: string): Promise<void> {
    await page.locator(`${FIG} textarea.code-editor-input`).focus();
    await page.keyboard.press('Control+a');
    await page.keyboard.insertText(text);
}

/** Which pixels of a W × H view hit, from the field check's render on the GPU (rows bottom-up). */
function gpuHits(page: Page): Promise<boolean[]> {
    return page.locator(FIG).evaluate((f, [w, h]) => {
        const widget = window.signedDistance.widgets.get(f as HTMLElement) as unknown as Shown;
        return Array.from(widget.renderPixels(w, h, { float: true, defines: { FIELD_CHECK: true } }).data).filter((_, i) => i % 4 === 3).map((x) => x === 2);
    }, [W, H]);
}

/** The twin's hits for a sphere of radius r seen from the default camera. */
function twinHits(r: number): boolean[] {
    const eye = orbitEye(camera);
    return Array.from({ length: W * H }, (_, i) => {
        const uv = [(2 * ((i % W) + 0.5) - W) / H, (2 * (Math.floor(i / W) + 0.5) - H) / H] as const;
        return raymarch((p) => length(p) - r, eye, pinholeRay(scale(eye, -1), uv, 1.8), PLAYGROUND.march).status === 'hit';
    });
}

/** Pixels (off the silhouette) where the GPU and the twin disagree. */
function disagreements(gpu: boolean[], twin: boolean[]): number {
    let wrong = 0;
    for (let i = 0; i < W * H; i++) {
        if (!onBorder(W, H, i % W, Math.floor(i / W), (x, y) => twin[y * W + x] !== twin[i]) && gpu[i] !== twin[i]) wrong++;
    }
    return wrong;
}

/** The field check's verdict on source, once it has run. */
async function checkOf(page: Page, source: string): Promise<{ kind: string; text: string }> {
    await typeSource(page, source);
    await waitRunning(page, source);
    await settled(page);
    return page.locator(`${FIG} .playground-check`).evaluate((n) => ({ kind: (n as HTMLElement).dataset.verdict!, text: n.textContent! }));
}

/** Waits until the program running now has drawn and its checks have run. */
async function settled(page: Page): Promise<void> {
    await page.waitForFunction(() => (document.querySelector('figure[data-widget="playground"] .playground-check') as HTMLElement).dataset.verdict !== 'pending', null, { timeout: 30_000 });
}

/** Pixels (off the silhouette) of the unit sphere whose colour with these stages on (and this albedo, else the clay) differs from the twin's by more than 3/255, of those compared. */
async function colourMisses(page: Page, stages: readonly Stage[], albedo?: (p: Vec3) => Rgb): Promise<{ off: number; compared: number }> {
    await page.locator(FIG).evaluate((f, on) => window.signedDistance.widgets.get(f as HTMLElement)!.set(Object.fromEntries(on)), STAGES.map((s) => [s, stages.includes(s)]));
    const image = await renderWidget(page, 'playground', W, H);
    const twin = twinHits(1);
    let off = 0;
    let compared = 0;
    for (let y = 0; y < H; y++) {
        for (let x = 0; x < W; x++) {
            const i = (H - 1 - y) * W + x; // renderWidget's rows run top-down
            if (onBorder(W, H, x, y, (nx, ny) => twin[ny * W + nx] !== twin[y * W + x])) continue;
            const colour = playgroundPixel((p) => length(p) - 1, [x + 0.5, y + 0.5], [W, H], orbitEye(camera), [0, 0, 0], new Set(stages), albedo);
            compared++;
            // Before the tone map, light can be brighter than the display shows: the canvas clamps it.
            if (colour.some((c, k) => Math.abs(255 * Math.min(Math.max(c, 0), 1) - image.data[4 * i + k]) > 3)) off++;
        }
    }
    return { off, compared };
}

/** Opens the page at this address with the playground on screen and ready. */
async function openPlayground(session: { browser: Browser; site: { url: string } }, address: string) {
    const opened = await openPage(session.browser, address);
    await opened.page.locator(FIG).scrollIntoViewIfNeeded();
    await opened.page.waitForFunction(() => document.querySelector('figure[data-widget="playground"]')!.getAttribute('data-state') === 'ready', null, { timeout: 30_000 });
    return opened;
}

forEachBackend('the playground', PAGE, (session) => {
    test('the sphere preset draws the twin’s sphere, and typing a new radius draws the new one', async () => {
        const { page } = session;
        await page.locator(FIG).scrollIntoViewIfNeeded();
        assert.equal(await running(page), PRESETS[0].source);
        const before = await gpuHits(page);
        assert.equal(disagreements(before, twinHits(1)), 0);
        // The colours too, with Level 4's stages switched on one by one: the GPU against the renderer's twin.
        for (let i = 0; i <= STAGES.length; i++) {
            const { off, compared } = await colourMisses(page, STAGES.slice(0, i));
            assert.ok(off <= 0.01 * compared, `${STAGES.slice(0, i).join(', ') || 'silhouette'}: ${off} of ${compared} pixels differ from the twin by more than 3/255`);
        }
        const smaller = 'float map(vec3 p) {\n    return sdSphere(p, 0.6);\n}\n';
        await typeSource(page, smaller);
        await waitRunning(page, smaller);
        const after = await gpuHits(page);
        assert.equal(disagreements(after, twinHits(0.6)), 0);
        assert.ok(after.filter(Boolean).length < 0.5 * before.filter(Boolean).length);
    });

    test('a reader’s albedo(p) colours the surface in the materials stage, as the twin does with it', async () => {
        const { page } = session;
        const source = 'vec3 albedo(vec3 p) {\n    return p.y > 0.0 ? vec3(0.9, 0.1, 0.1) : vec3(0.1, 0.2, 0.9);\n}\n\nfloat map(vec3 p) {\n    return sdSphere(p, 1.0);\n}\n';
        await typeSource(page, source);
        await waitRunning(page, source);
        const albedo = (p: Vec3): Rgb => (p[1] > 0 ? [0.9, 0.1, 0.1] : [0.1, 0.2, 0.9]);
        for (const stages of [STAGES.filter((s) => s !== 'materials'), STAGES] as readonly (readonly Stage[])[]) {
            const { off, compared } = await colourMisses(page, stages, stages.includes('materials') ? albedo : undefined);
            assert.ok(off <= 0.01 * compared, `${stages.join(', ')}: ${off} of ${compared} pixels differ from the twin by more than 3/255`);
        }
        const image = await renderWidget(page, 'playground', W, H);
        const centre = 4 * ((H / 2) * W + W / 2);
        assert.ok(image.data[centre] > 2 * image.data[centre + 1], `the sphere's top is red: ${image.data.slice(centre, centre + 3)}`);
        await typeSource(page, PRESETS[0].source);
        await waitRunning(page, PRESETS[0].source);
    });

    behaviourTest(session, 'an error shows on its line, in words, while the last good picture stays', async () => {
        const { page } = session;
        const good = await running(page);
        const shot = await page.locator(`${FIG} canvas.stage-canvas`).screenshot();
        await typeSource(page, 'float map(vec3 p) {\n    float r = 0.6;\n    return sdSphere(p, radiu);\n}\n');
        await page.waitForSelector(`${FIG} .code-editor-issue`, { timeout: 20_000 });
        assert.deepEqual(await page.locator(`${FIG} .code-editor-number.has-issue`).allInnerTexts(), ['3']);
        assert.match(await page.locator(`${FIG} .code-editor-issue`).first().innerText(), /^line 3 radiu is not declared here/);
        assert.equal(await running(page), good);
        assert.ok(shot.equals(await page.locator(`${FIG} canvas.stage-canvas`).screenshot()), 'the picture changed');
        assert.equal(await page.locator(`${FIG} .stage-error:not([hidden])`).count(), 0);
    });

    test('a loop that never ends is cut by the budget within seconds, the page responsive and the loop named', async () => {
        const { page } = session;
        const hanging = [
            ['for', 'for (int i = 0; i < 1; i += 0) { d += 1e-9; if (d > 1e30) break; }'],
            ['while', 'while (true) d += 1e-9;'],
            ['do-while', 'do { d += 1e-9; } while (d < 1e30);'],
        ];
        for (const [kind, loop] of hanging) {
            const source = `float map(vec3 p) {\n    float d = 0.0;\n    ${loop}\n    return length(p) - 1.0 + 0.0 * d;\n}\n`;
            // The longest the page's main thread went without running a task, from the edit to the note.
            await page.evaluate(() => {
                const watch = window as unknown as { stall: number; last: number; ticking: number };
                watch.stall = 0;
                watch.last = performance.now();
                clearInterval(watch.ticking);
                watch.ticking = window.setInterval(() => {
                    const now = performance.now();
                    watch.stall = Math.max(watch.stall, now - watch.last);
                    watch.last = now;
                }, 20);
            });
            const start = Date.now();
            await typeSource(page, source);
            await waitRunning(page, source);
            await page.waitForFunction(() => /line 3 was cut short/.test(document.querySelector('figure[data-widget="playground"] .playground-loops')!.textContent!), null, { timeout: 20_000 });
            const seconds = (Date.now() - start) / 1000;
            const stall = await page.evaluate(() => (window as unknown as { stall: number }).stall);
            console.log(`${session.backend} ${kind}: answered in ${seconds.toFixed(1)} s, the longest stall ${stall.toFixed(0)} ms`);
            assert.ok(seconds < 10, `${kind}: ${seconds} s`);
            assert.ok(stall < 3000, `${kind}: the page stalled ${stall} ms`);
            assert.equal(await running(page), source, `${kind}: the guard took the code off`);
        }
        await page.evaluate(() => clearInterval((window as unknown as { ticking: number }).ticking));
        assert.match(await page.locator(`${FIG} .code-editor-hint`).innerText(), /1,024 passes each time it starts, and your loops 16,384 in all for each pixel/);
    });

    test('a Mandelbulb’s own loop, written out, is never cut: no pixel of its picture reaches the budget, and no note', async () => {
        const { page } = session;
        const bulb = [
            'float map(vec3 p) {',
            '    vec3 z = p;',
            '    float dr = 1.0;',
            '    float r = max(length(z), 1e-20);',
            '    for (int i = 0; i < 10 && r < 2.0; i++) {',
            '        dr = 8.0 * pow(r, 7.0) * dr + 1.0;',
            '        float theta = 8.0 * acos(clamp(z.z / r, -1.0, 1.0));',
            '        float phi = 8.0 * atan(z.y, z.x);',
            '        z = pow(r, 8.0) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta)) + p;',
            '        r = max(length(z), 1e-20);',
            '    }',
            '    return 0.5 * log(r) * r / dr;',
            '}',
        ].join('\n');
        await typeSource(page, bulb);
        await waitRunning(page, bulb);
        await settled(page);
        assert.equal(await page.locator(`${FIG} .playground-loops`).innerText(), '');
        const [budgeted, report] = await page.locator(FIG).evaluate((f, [w, h]) => {
            const widget = window.signedDistance.widgets.get(f as HTMLElement) as unknown as { renderPixels(w: number, h: number, o: object): { data: ArrayLike<number> } };
            return [false, true].map((float) => Array.from(widget.renderPixels(w, h, { float, defines: float ? { LOOP_REPORT: true } : {} }).data));
        }, [W, H]);
        assert.ok(budgeted.some((x, i) => i % 4 !== 3 && x > 40), 'the picture is dark');
        // No pass of the loop was refused in any pixel, so every pixel computed what it did without a budget.
        assert.equal(report.filter((x, i) => i % 4 === 0 && x > 0).length, 0, 'the budget cut the loop');
    });

    behaviourTest(session, 'a missing } is reported on the reader’s last line, and rough compiler messages are in plain words', async () => {
        const { page } = session;
        await typeSource(page, 'float map(vec3 p) {\n    return sdSphere(p, 1.0);\n');
        await page.waitForSelector(`${FIG} .code-editor-issue`, { timeout: 20_000 });
        assert.deepEqual(await page.locator(`${FIG} .code-editor-number.has-issue`).allInnerTexts(), ['2']);
        assert.match(await page.locator(`${FIG} .code-editor-issue`).first().innerText(), /^line 2 map\(\) is not closed: a \} is missing/);
        const cases: [string, RegExp][] = [
            ['float map(vec3 p) {\n    float r = 1;\n    return length(p) - r;\n}\n', /^line 2 an int cannot be stored in a float: write a float with its point, 1\.0 rather than 1$/],
            ['float map(vec3 p) {\n    return vec3(1.0);\n}\n', /^line 2 the value returned is not of the type the function promises$/],
            ['float map(vec3 p) {\n    return length(p) - 2;\n}\n', /^line 2 - cannot combine a float and an int: write a float with its point/],
        ];
        for (const [source, message] of cases) {
            await typeSource(page, source);
            await page.waitForFunction((m) => new RegExp(m).test(document.querySelector('figure[data-widget="playground"] .code-editor-issue')?.textContent ?? ''), message.source, { timeout: 20_000 });
            assert.doesNotMatch(await page.locator(`${FIG} .code-editor-issues`).innerText(), /shaders\/|'|: *$/);
        }
    });

    behaviourTest(session, 'helpers named like the renderer’s own functions draw', async () => {
        const { page } = session;
        const source = [
            'float shadow(vec3 p, vec3 n, float t) { return 0.0; }',
            'vec3 fog(vec3 color, vec3 rd, float t) { return color; }',
            'vec3 light(vec3 p, vec3 n, vec3 rd, float t, bool withShadows) { return n; }',
            'float ambientOcclusion(vec3 p, vec3 n) { return 1.0; }',
            'vec3 render(vec3 ro, vec3 rd) { return rd; }',
            'vec3 calcNormal(vec3 p, float t) { return p; }',
            'float map(vec3 p) {',
            '    return sdSphere(p, 0.6) + shadow(p, p, 0.0) + ambientOcclusion(p, p) - 1.0;',
            '}',
        ].join('\n');
        await typeSource(page, source);
        await waitRunning(page, source);
        assert.equal(await page.locator(`${FIG} .code-editor-issue`).count(), 0);
        assert.equal(disagreements(await gpuHits(page), twinHits(0.6)), 0);
    });

    behaviourTest(session, 'an annotated uniform becomes a slider that changes the picture without a recompile', async () => {
        const { page } = session;
        const source = 'uniform float size; // slider 0.2 1.2 0.5\n\nfloat map(vec3 p) {\n    return sdSphere(p, size);\n}\n';
        await typeSource(page, source);
        await waitRunning(page, source);
        const slider = page.getByRole('slider', { name: /^size, your slider/ });
        assert.equal(await slider.count(), 1);
        assert.equal(disagreements(await gpuHits(page), twinHits(0.5)), 0);
        const compiles = await countCompiles(page);
        await slider.focus();
        await page.keyboard.press('End');
        assert.equal(disagreements(await gpuHits(page), twinHits(1.2)), 0);
        assert.equal(await compiles(), 0);
        assert.match(await page.locator(`${FIG} .playground-slider-box`).innerText(), /size = 1\.20/);
    });

    behaviourTest(session, 'code that reads u_time plays: its picture moves while playing, holds while paused and follows the time slider', async () => {
        const { page } = session;
        const clock = page.locator(`${FIG} .playground-clock`);
        assert.equal(await clock.isVisible(), false);
        const hero = PRESETS.find((preset) => preset.id === 'hero')!.source;
        await typeSource(page, hero);
        await waitRunning(page, hero);
        const picture = () => page.locator(FIG).evaluate((f) => Array.from((window.signedDistance.widgets.get(f as HTMLElement) as unknown as Shown).renderPixels(48, 24, {}).data).join());
        const moment = () => page.locator(FIG).evaluate((f) => (window.signedDistance.widgets.get(f as HTMLElement) as unknown as { clock: { moment(): number } }).clock.moment());
        const pause = clock.getByRole('button', { name: 'pause the animation' });
        await pause.waitFor();
        const first = await picture();
        const played = await moment();
        await page.waitForFunction(([at]) => (window.signedDistance.widgets.get(document.querySelector('figure[data-widget="playground"]')!) as unknown as { clock: { moment(): number } }).clock.moment() > at + 1, [played]);
        assert.notEqual(await picture(), first);
        await pause.click();
        const held = await picture();
        const heldAt = await moment();
        await page.waitForTimeout(300); // a paused clock must not move however long one waits
        assert.equal(await moment(), heldAt);
        assert.equal(await picture(), held);
        const slider = clock.getByRole('slider', { name: /time in seconds/ });
        await slider.fill('12');
        assert.equal(await moment(), 12);
        assert.notEqual(await picture(), held);
        assert.match(await clock.innerText(), /12\.0 s/);
        await clock.getByRole('button', { name: 'play the animation' }).click();
        await typeSource(page, PRESETS[0].source);
        await waitRunning(page, PRESETS[0].source);
        assert.equal(await clock.isVisible(), false);
    });

    behaviourTest(session, 'the wheel and + and − move the camera nearer and farther, within the distance’s range', async () => {
        const { page } = session;
        const distance = () => page.locator(FIG).evaluate((f) => window.signedDistance.widgets.get(f as HTMLElement)!.state.distance as number);
        const canvas = page.locator(`${FIG} canvas.stage-canvas`);
        const start = await distance();
        const box = (await canvas.boundingBox())!;
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        await page.mouse.wheel(0, 100);
        await page.waitForFunction((d) => (window.signedDistance.widgets.get(document.querySelector('figure[data-widget="playground"]')!)!.state.distance as number) > d, start);
        for (let i = 0; i < 30; i++) await page.mouse.wheel(0, 400);
        await page.waitForFunction((d) => window.signedDistance.widgets.get(document.querySelector('figure[data-widget="playground"]')!)!.state.distance === d, PLAYGROUND_SCHEMA.distance.max);
        await canvas.focus();
        await page.keyboard.press('+');
        assert.ok(await distance() < PLAYGROUND_SCHEMA.distance.max);
        for (let i = 0; i < 40; i++) await page.keyboard.press('+');
        assert.equal(await distance(), PLAYGROUND_SCHEMA.distance.min);
        await page.keyboard.press('-');
        assert.ok(await distance() > PLAYGROUND_SCHEMA.distance.min);
        await page.locator(FIG).evaluate((f, d) => window.signedDistance.widgets.get(f as HTMLElement)!.set({ distance: d }), start);
    });

    behaviourTest(session, 'the palette types its call at the caret', async () => {
        const { page } = session;
        const source = 'float map(vec3 p) {\n    return ;\n}\n';
        await typeSource(page, source);
        await page.locator(`${FIG} textarea.code-editor-input`).evaluate((n: HTMLTextAreaElement) => n.setSelectionRange(31, 31));
        await page.locator(`${FIG} .playground-palette summary`).click();
        await page.getByRole('button', { name: /^sdTorus\(p, 0\.6, 0\.15\)/ }).click();
        const expected = 'float map(vec3 p) {\n    return sdTorus(p, 0.6, 0.15);\n}\n';
        assert.equal(await page.locator(`${FIG} textarea.code-editor-input`).inputValue(), expected);
        await waitRunning(page, expected);
        await page.locator(`${FIG} .playground-palette summary`).click();
    });

    test('the field check flags 3·(|p| − 1) and passes |p| − 1', async () => {
        const { page } = session;
        const steep = await checkOf(page, 'float map(vec3 p) {\n    return 3.0 * (length(p) - 1.0);\n}\n');
        assert.equal(steep.kind, 'steep', steep.text);
        assert.match(steep.text, /max \|∇f\| = 3\.0\d.*rays can tunnel.*MAP_LIPSCHITZ 3\.0\d/);
        const fine = await checkOf(page, 'float map(vec3 p) {\n    return length(p) - 1.0;\n}\n');
        assert.equal(fine.kind, 'fine', fine.text);
        assert.match(fine.text, /max \|∇f\| = 1\.0\d/);
        const declared = await checkOf(page, '#define MAP_LIPSCHITZ 3.0\nfloat map(vec3 p) {\n    return 3.0 * (length(p) - 1.0);\n}\n');
        assert.equal(declared.kind, 'fine', declared.text);
        const timid = await checkOf(page, 'float map(vec3 p) {\n    return 0.3 * (length(p) - 1.0);\n}\n');
        assert.equal(timid.kind, 'timid', timid.text);
    });

    test('a field that is no distance is named for what it is, and told no factor of 0', async () => {
        const { page } = session;
        const cases: [string, string, RegExp][] = [
            ['flat', 'return 0.5;', /does not change over the visible region/],
            ['discarded', 'discard;\n    return 0.0;', /discards every pixel/],
            ['inside', 'return length(p) - 1e30;', /no surface in view: the camera is inside the shape/],
            // NaN on the side of x = 0 away from the camera.
            ['not-a-number', 'return p.x < 0.0 ? uintBitsToFloat(0x7fc00000u) : length(p) - 1.0;', /not a number \(NaN\).*first such point x < 0.*Where it is finite, max \|∇f\| = 1\.0/],
        ];
        for (const [kind, body, message] of cases) {
            const verdict = await checkOf(page, `float map(vec3 p) {\n    ${body}\n}\n`);
            assert.equal(verdict.kind, kind, verdict.text);
            assert.match(verdict.text, message);
            assert.doesNotMatch(verdict.text, /MAP_LIPSCHITZ [\d.]/);
        }
    });

    behaviourTest(session, 'choosing a preset loads it, and the reader’s code stays one step away: Ctrl-Z, and Your code in the list', async () => {
        const { page } = session;
        const mine = 'float map(vec3 p) {\n    return sdTorus(p, 0.7, 0.2);\n}\n';
        await typeSource(page, mine);
        await waitRunning(page, mine);
        const menu = page.locator(FIG).getByRole('combobox', { name: 'Start from' });
        assert.equal(await menu.inputValue(), 'yours');
        const repeat = PRESETS.find((preset) => preset.id === 'repeat')!.source;
        await menu.selectOption('repeat');
        await waitRunning(page, repeat);
        assert.equal(await page.locator(`${FIG} textarea.code-editor-input`).inputValue(), repeat);
        await page.locator(`${FIG} textarea.code-editor-input`).focus();
        await page.keyboard.press('Control+z');
        assert.equal(await page.locator(`${FIG} textarea.code-editor-input`).inputValue(), mine);
        await waitRunning(page, mine);
        assert.equal(await menu.inputValue(), 'yours');
        await menu.selectOption('sphere');
        await waitRunning(page, PRESETS[0].source);
        await menu.selectOption('yours');
        await waitRunning(page, mine);
        assert.equal(await page.locator(`${FIG} textarea.code-editor-input`).inputValue(), mine);
    });

    behaviourTest(session, 'a link with settings to a figure of another level scrolls it into view, as its bare #id would', async () => {
        const figure = 'figure[data-widget="lipschitz-promise"]';
        const { page, problems } = await openPage(session.browser, `${session.site.url}levels/1-distance.html#lipschitz-promise?px=0.5`);
        await page.waitForFunction((selector) => window.signedDistance?.widgets.has(document.querySelector<HTMLElement>(selector)!), figure, { timeout: 20_000 });
        const top = await page.locator(figure).evaluate((f) => f.getBoundingClientRect().top);
        assert.ok(Math.abs(top) < 100, `the figure's top is at ${top} px`);
        assert.equal(await page.locator(figure).evaluate((f) => window.signedDistance.widgets.get(f as HTMLElement)!.state.px), 0.5);
        assert.deepEqual(problems.console, []);
        await page.close();
    });

    behaviourTest(session, 'Copy link round-trips the source, the sliders and the camera, over the code a browser keeps, on opening and reloading, scrolled to', async () => {
        const { page } = session;
        const source = 'uniform float size; // slider 0.2 1.2 0.5\nfloat map(vec3 p) {\n    return sdBox(p, vec3(size));\n}\n';
        await typeSource(page, source);
        await waitRunning(page, source);
        await page.getByRole('slider', { name: /^size, your slider/ }).focus();
        await page.keyboard.press('Home');
        await page.locator(`${FIG} canvas.stage-canvas`).focus();
        await page.keyboard.press('ArrowLeft');
        await page.keyboard.press('+');
        await page.locator(FIG).getByRole('button', { name: 'Copy link' }).click();
        await page.waitForFunction(() => location.hash.startsWith('#playground?code='));
        const link = page.url();
        const state = await page.locator(FIG).evaluate((f) => JSON.stringify(window.signedDistance.widgets.get(f as HTMLElement)!.state));
        // A browser that keeps other code of its reader's.
        const { page: reader, problems } = await openPlayground(session, session.site.url + PAGE);
        const other = 'float map(vec3 p) {\n    return sdTorus(p, 0.6, 0.2);\n}\n';
        await typeSource(reader, other);
        await waitRunning(reader, other);
        await settled(reader);
        // The page differs from the link only in its hash: it is loaded afresh, as a pasted link is.
        for (const open of [() => reopen(reader, link), () => reader.reload()]) {
            await open();
            await waitRunning(reader, source);
            assert.equal(await reader.locator(`${FIG} textarea.code-editor-input`).inputValue(), source);
            await reader.waitForFunction(() => /size = 0\.20/.test((document.querySelector('figure[data-widget="playground"] .playground-slider-box') as HTMLElement).innerText));
            assert.equal(await reader.locator(FIG).evaluate((f) => JSON.stringify(window.signedDistance.widgets.get(f as HTMLElement)!.state)), state);
            const top = await reader.locator(FIG).evaluate((f) => f.getBoundingClientRect().top);
            assert.ok(Math.abs(top) < 100, `the playground's top is at ${top} px`);
            const menu = reader.locator(FIG).getByRole('combobox', { name: 'Start from' });
            assert.equal(await menu.inputValue(), 'link');
            assert.deepEqual(await menu.locator('option').allInnerTexts(), ['Your code', 'The link’s code', ...PRESETS.map((preset) => preset.title)]);
            await settled(reader);
        }
        await reader.locator(FIG).getByRole('combobox', { name: 'Start from' }).selectOption('yours');
        await waitRunning(reader, other);
        assert.deepEqual(problems.console, []);
        await reader.close();
    });

    behaviourTest(session, 'a source too long for a link says so and leaves the address alone', async () => {
        const { page } = session;
        // A comment of pseudo-random digits barely compresses: far past the 8 KB a link may hold.
        let seed = 1;
        const noise = Array.from({ length: 24_000 }, () => ((seed = (seed * 48271) % 2147483647) % 16).toString(16)).join('');
        const before = page.url();
        await typeSource(page, `// ${noise}\nfloat map(vec3 p) {\n    return length(p) - 1.0;\n}\n`);
        const button = page.locator(FIG).getByRole('button', { name: 'Copy link' });
        await button.click();
        await page.locator(FIG).getByRole('button', { name: 'Too long for a link' }).waitFor();
        assert.match(await page.locator(`${FIG} .playground-note`).innerText(), /No link made: .*8/);
        assert.equal(page.url(), before);
    });

    behaviourTest(session, 'a linked program is drawn once small before it is drawn at full size', async () => {
        const { page } = session;
        const source = 'float map(vec3 p) {\n    return sdTorus(p, 0.9, 0.3);\n}\n';
        await typeSource(page, source);
        await waitRunning(page, source);
        await page.locator(FIG).getByRole('button', { name: 'Copy link' }).click();
        await page.waitForFunction(() => location.hash.startsWith('#playground?code='));
        const linked = await session.browser.newPage({ viewport: { width: 1100, height: 900 } });
        // Every drawing-buffer width the playground's canvas takes, from the first frame on.
        await linked.addInitScript(() => {
            const widths: number[] = ((window as unknown as { playgroundWidths: number[] }).playgroundWidths = []);
            const watch = () => {
                const canvas = document.querySelector<HTMLCanvasElement>('figure[data-widget="playground"] canvas.stage-canvas');
                if (canvas && canvas.width !== widths.at(-1)) widths.push(canvas.width);
                requestAnimationFrame(watch);
            };
            requestAnimationFrame(watch);
        });
        await linked.goto(page.url());
        await linked.locator(FIG).scrollIntoViewIfNeeded();
        await waitRunning(linked, source);
        const full = await linked.locator(`${FIG} canvas.stage-canvas`).evaluate((c) => Math.round((c as HTMLCanvasElement).clientWidth * devicePixelRatio));
        await linked.waitForFunction((full) => document.querySelector<HTMLCanvasElement>('figure[data-widget="playground"] canvas.stage-canvas')!.width === full, full, { timeout: 20_000 });
        const widths = await linked.evaluate(() => (window as unknown as { playgroundWidths: number[] }).playgroundWidths);
        const small = widths.findIndex((w) => Math.abs(w - full * 0.12) <= 2);
        assert.ok(small >= 0 && small < widths.lastIndexOf(full), `widths ${widths}, full ${full}`);
        await linked.close();
    });

    behaviourTest(session, 'hostile and broken links give the playground’s own scene and a note', async () => {
        const markup = Buffer.from(JSON.stringify({ v: 1, source: '<img src=x onerror=alert(1)>', knobs: { a: 1e999 }, camera: {} })).toString('base64url');
        for (const code of ['AAAA', markup, 'A'.repeat(40_000)]) {
            const { page, problems } = await openPlayground(session, `${session.site.url}${PAGE}#playground?code=${code}`);
            assert.equal(await page.locator(`${FIG} textarea.code-editor-input`).inputValue(), PRESETS[0].source, code.slice(0, 20));
            assert.match(await page.locator(`${FIG} .playground-note`).innerText(), /could not be read/);
            assert.equal(await page.locator('img[src="x"]').count(), 0);
            assert.deepEqual(problems.console, []);
            await page.close();
        }
    });

    behaviourTest(session, 'a lost context is recovered from, and the code that lost it waits for a click', async () => {
        const { page } = session;
        const good = await running(page);
        const risky = 'float map(vec3 p) {\n    return sdSphere(p, 0.8) - 0.0;\n}\n';
        await typeSource(page, risky);
        // The loss comes as soon as the new program is adopted, as a GPU reset would.
        await page.evaluate((text) => new Promise<void>((resolve) => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="playground"]')!;
            const widget = window.signedDistance.widgets.get(figure) as unknown as Shown;
            const wait = () => {
                if (widget.running.source !== text) return void requestAnimationFrame(wait);
                // A lost context gives no extensions: the test keeps this one to restore it.
                const lose = figure.querySelector('canvas')!.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
                (window as unknown as { lose: WEBGL_lose_context }).lose = lose;
                lose.loseContext();
                resolve();
            };
            wait();
        }), risky);
        await page.waitForSelector(`${FIG} .playground-note:not([hidden]) button`);
        assert.match(await page.locator(`${FIG} .playground-note`).innerText(), /GPU stopped.*back to the last code that drew in time/s);
        assert.equal(await running(page), good);
        await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
        await page.waitForFunction(() => document.querySelector('figure[data-widget="playground"]')!.getAttribute('data-state') === 'ready');
        assert.equal(await running(page), good);
        assert.equal(await page.locator(`${FIG} textarea.code-editor-input`).inputValue(), risky);
        // Opening the page again keeps it waiting; the click runs it.
        await page.goto(session.site.url + PAGE);
        await page.locator(FIG).scrollIntoViewIfNeeded();
        await page.waitForFunction(() => document.querySelector('figure[data-widget="playground"]')?.getAttribute('data-state') === 'ready', null, { timeout: 30_000 });
        assert.equal(await page.locator(`${FIG} textarea.code-editor-input`).inputValue(), risky);
        assert.notEqual(await running(page), risky);
        await page.locator(FIG).getByRole('button', { name: 'Run my code anyway' }).click();
        await waitRunning(page, risky);
    });

    behaviourTest(session, 'Shadertoy and STL exports download their files, the STL at the longest side asked for', async () => {
        const { page } = session;
        const [shader] = await Promise.all([page.waitForEvent('download'), page.locator(FIG).getByRole('button', { name: 'Export for Shadertoy' }).click()]);
        assert.equal(shader.suggestedFilename(), 'playground-shadertoy.glsl');
        assert.match(await page.locator(`${FIG} .playground-export-code`).inputValue(), /void mainImage\(out vec4 fragColor, in vec2 fragCoord\)/);
        await page.locator(FIG).getByRole('combobox', { name: 'STL grid size' }).selectOption('96');
        const [stl] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator(FIG).getByRole('button', { name: 'Export STL' }).click()]);
        assert.equal(stl.suggestedFilename(), 'playground.stl');
        const status = await page.locator(`${FIG} .playground-export-status`).innerText();
        const triangles = Number(/([\d,]+) triangles/.exec(status)![1].replace(/,/g, ''));
        assert.ok(triangles > 5000, status);
        const [longest] = /[\d.]+ × [\d.]+ × [\d.]+ mm/.exec(status)![0].split(' × ').map(parseFloat).sort((a, b) => b - a);
        assert.equal(longest, 50, status);
        await page.locator(FIG).getByRole('spinbutton', { name: 'STL longest side in millimetres' }).fill('80');
        const [small] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.locator(FIG).getByRole('combobox', { name: 'STL grid size' }).selectOption('64').then(() => page.locator(FIG).getByRole('button', { name: 'Export STL' }).click())]);
        assert.equal(small.suggestedFilename(), 'playground.stl');
        assert.match(await page.locator(`${FIG} .playground-export-status`).innerText(), /^Downloaded playground\.stl: (80 × [\d.]+ × [\d.]+|[\d.]+ × 80 × [\d.]+|[\d.]+ × [\d.]+ × 80) mm,/);
    });

    behaviourTest(session, 'keyboard only: presets, the editor, the palette and the camera', async () => {
        const { page } = session;
        const yaw = await page.locator(FIG).evaluate((f) => window.signedDistance.widgets.get(f as HTMLElement)!.state.yaw as number);
        await page.locator(`${FIG} canvas.stage-canvas`).focus();
        await page.keyboard.press('ArrowRight');
        assert.notEqual(await page.locator(FIG).evaluate((f) => window.signedDistance.widgets.get(f as HTMLElement)!.state.yaw as number), yaw);
        await page.locator(FIG).getByRole('combobox', { name: 'Start from' }).focus();
        await page.keyboard.press('End');
        await waitRunning(page, PRESETS.at(-1)!.source);
        await page.keyboard.press('Tab');
        assert.ok(await page.locator(`${FIG} textarea.code-editor-input`).evaluate((n) => n === document.activeElement));
        await page.keyboard.press('Control+End');
        await page.keyboard.press('Escape');
        await page.keyboard.press('Tab');
        await page.keyboard.press('Enter');
        await page.keyboard.press('Tab');
        await page.keyboard.press('Enter');
        assert.equal(await page.locator(`${FIG} textarea.code-editor-input`).inputValue(), PRESETS.at(-1)!.source + PALETTE[0].insert);
    });

    behaviourTest(session, 'the editor is as wide as the presets’ lines at 1280 px, and on a phone the picture stays in sight over the code', async () => {
        const { page } = session;
        const longest = Math.max(...PRESETS.flatMap((preset) => preset.source.split('\n').map((line) => [...line].length)));
        await page.setViewportSize({ width: 1280, height: 900 });
        await page.locator(FIG).scrollIntoViewIfNeeded();
        const columns = await page.locator(`${FIG} textarea.code-editor-input`).evaluate((node: HTMLTextAreaElement) => {
            const style = getComputedStyle(node);
            const measure = document.createElement('canvas').getContext('2d')!;
            measure.font = `${style.fontSize} ${style.fontFamily}`;
            return (node.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight)) / measure.measureText('0').width;
        });
        await page.screenshot({ path: '/tmp/playground-1280.png' });
        assert.ok(columns >= longest, `${columns.toFixed(1)} columns for lines of ${longest}`);
        await page.setViewportSize({ width: 390, height: 844 });
        // The code scrolled up to the top of the window: the picture, which comes before it, stays there.
        await page.locator(`${FIG} textarea.code-editor-input`).focus();
        await page.locator(`${FIG} .code-editor-hint`).evaluate((node) => node.scrollIntoView({ block: 'start' }));
        const canvas = await page.locator(`${FIG} canvas.stage-canvas`).evaluate((node) => node.getBoundingClientRect().toJSON() as DOMRect);
        await page.screenshot({ path: '/tmp/playground-390.png' });
        assert.ok(canvas.top >= 0 && canvas.bottom <= 844 && canvas.width > 300, `the picture spans ${canvas.top}–${canvas.bottom} px, ${canvas.width} px wide`);
        await page.setViewportSize({ width: 1100, height: 900 });
    });

    test('no console errors or foreign requests', () => {
        assert.deepEqual(session.problems, { console: [], foreignRequests: [] });
    });
});
