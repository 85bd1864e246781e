// The live glyph on both back ends, fed the built-in ring glyph so every number is the same on any
// machine: its texture byte for byte as the twin builds it, the filtered channels and the colours
// against the twin at pixel centres, goldens, zoom by slider, wheel, pinch and keys, labels and the
// announced readout, no idle draws, a lost context, permalinks and a clean console.
import { before, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import type { PageProblems } from '../helpers/browser.ts';
import { compareImages } from '../helpers/images.ts';
import { describeWithSite, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { pageBytes, pagePicture } from '../helpers/transfer.ts';
import { countDrawCalls, drawCallsDuring, loseAndRestore } from '../helpers/context-loss.ts';
import { compareChannel, twinImage, widgetState } from '../helpers/plane.ts';
import { GLYPH_EFFECTS, type GlyphView, glyphPixel, liveGlyphColor, pointerToGlyph } from '../../lib/scenes/live-glyph.ts';
import { buildGlyphTexture, glyphDistance, glyphSource, sampleGlyph } from '../../lib/glyph/glyph-texture.ts';
import { RING_MASK, openLiveGlyph, useRingGlyph } from '../helpers/live-glyph.ts';
import type { Vec2 } from '../../lib/vec.ts';

const WIDGET = 'live-glyph';
const ring = glyphSource(RING_MASK);
const figure = `figure[data-widget="${WIDGET}"]`;
const viewOf = (state: Record<string, unknown>): GlyphView => ({ center: [Number(state.cx), Number(state.cy)], zoom: Number(state.zoom) });

forEachBackend('live glyph', 'levels/5-worlds.html', (session) => {
    let page: Page;
    before(async () => {
        ({ page } = session);
        await useRingGlyph(page);
    });

    test('the texture the page builds from the ring glyph is the twin\'s, byte for byte', async () => {
        for (const size of ['16', '128', '64']) {
            await setWidgetState(page, WIDGET, { size });
            const bytes = await pageBytes(page, (selector) => (window.signedDistance.widgets.get(document.querySelector<HTMLElement>(selector)!)! as unknown as { glyphTexture: { data: Uint8Array } }).glyphTexture.data, figure);
            assert.deepEqual(bytes, Uint8Array.from(buildGlyphTexture(ring, Number(size)).data), `size ${size}`);
        }
    });

    for (const [size, view] of [[64, { center: [0.5, 0.5], zoom: 1.25 }], [16, { center: [0.62, 0.7], zoom: 7 }], [128, { center: [0.3, 0.3], zoom: 20 }]] as const) {
        test(`the filtered distance and bitmap match the twin at pixel centres (${size}², zoom ${view.zoom})`, async () => {
            await setWidgetState(page, WIDGET, { size: String(size), zoom: view.zoom, cx: view.center[0], cy: view.center[1], effect: 'plain' });
            const texture = buildGlyphTexture(ring, size);
            const at = (c: Vec2, res: Vec2) => sampleGlyph(texture, glyphPixel(c, res, { center: [...view.center], zoom: view.zoom }).uv);
            const distance = await compareChannel(page, WIDGET, 160, 80, 0, (c, res) => glyphDistance(at(c, res)[0]));
            const coverage = await compareChannel(page, WIDGET, 160, 80, 1, (c, res) => at(c, res)[1]);
            const panels = await compareChannel(page, WIDGET, 160, 80, 2, (c, res) => glyphPixel(c, res, { center: [...view.center], zoom: view.zoom }).panel);
            assert.equal(panels.worst, 0, JSON.stringify(panels));
            assert.ok(distance.worst < 2e-5, JSON.stringify(distance));
            assert.ok(coverage.worst < 1e-4, JSON.stringify(coverage));
        });
    }

    for (const effect of GLYPH_EFFECTS) {
        test(`the colours match the twin's (${effect}, zoomed onto a corner)`, async () => {
            const view: GlyphView = { center: [0.66, 0.76], zoom: 6 };
            await setWidgetState(page, WIDGET, { size: '32', effect, zoom: view.zoom, cx: view.center[0], cy: view.center[1] });
            const texture = buildGlyphTexture(ring, 32);
            const gpu = await renderWidget(page, WIDGET, 240, 120);
            const twin = twinImage(240, 120, (c, res) => liveGlyphColor(c, res, view, texture, effect));
            // The one-pixel ink ramp is steep: a float32 rounding may move a pixel on it by a few levels.
            const result = compareImages(gpu, twin, { channel: 3, outlierShare: 0.01 });
            assert.ok(result.ok, result.message);
        });
    }

    // Each case starts from the default view at 64², whatever the tests before it left.
    const start = { size: '64', zoom: 1.25, cx: 0.5, cy: 0.5 };
    goldenTests(session, WIDGET, ([
        ['plain', { effect: 'plain' }], ['outline', { effect: 'outline' }], ['glow', { effect: 'glow' }], ['shadow', { effect: 'shadow' }],
        ['corner-zoom', { effect: 'plain', zoom: 12, cx: 0.68, cy: 0.79 }], ['size-16', { effect: 'outline', size: '16', zoom: 2 }],
    ] as const).map(([name, state]) => [name, { ...start, ...state }] as const));
});

async function canvasBox(page: Page) {
    const box = (await page.locator(`${figure} canvas`).boundingBox())!;
    return { ...box, size: [box.width, box.height] as [number, number] };
}

/**
 * Sets the zoom, centres the view and moves the mouse to a whole page pixel (wheel events carry
 * whole-pixel coordinates) at `share` of the canvas; returns the canvas and the texture point there.
 */
async function aimAt(page: Page, zoom: number, share: [number, number]) {
    await setWidgetState(page, WIDGET, { zoom, cx: 0.5, cy: 0.5 });
    const box = await canvasBox(page);
    const offset: [number, number] = [Math.round(box.x + box.width * share[0]) - box.x, Math.round(box.y + box.height * share[1]) - box.y];
    await page.mouse.move(box.x + offset[0], box.y + offset[1]);
    return { box, offset, point: pointerToGlyph(offset, box.size, viewOf(await widgetState(page, WIDGET))) };
}

describeWithSite('live glyph input on llvmpipe', 'llvmpipe', (session) => {
    let page: Page, problems: PageProblems, consoleAtLoad: number;
    before(async () => ({ page, problems, consoleAtLoad } = await openLiveGlyph(session)));

    test('every knob is labelled, the panels say what they hold, and the readout announces the texel size and the effect', async () => {
        assert.match(await page.locator(`${figure} canvas`).getAttribute('aria-label') ?? '', /^A live glyph: drag to move, wheel or pinch to zoom/);
        assert.deepEqual(await page.locator(`${figure} .glyph-label`).allTextContents(), ['bitmap 64 × 64', 'distance 64 × 64']);
        const slider = page.locator(`${figure} input[type="range"]`);
        assert.equal(await slider.getAttribute('aria-label'), 'magnification of both textures');
        assert.equal(await slider.getAttribute('aria-valuetext'), 'zoom = 1.3×');
        assert.deepEqual(await page.locator(`${figure} legend`).allTextContents(), ['effect', 'texture size', 'letter']);
        const readout = page.locator(`${figure} output`);
        assert.equal(await readout.evaluate((node) => node.tagName), 'OUTPUT'); // an implicit live region: changes are spoken
        await page.locator(`${figure} label`, { hasText: 'outline' }).click();
        await page.locator(`${figure} label`, { hasText: '16²' }).click();
        const height = (await canvasBox(page)).height;
        const expected = `one texel spans ${((height * 1.25) / 16).toFixed(1)} screen pixels · each texture 256 bytes · ink where d < 0, blue where 0 < d < 0.02`;
        // The readout is written in the frame that shows the new texture, which may come after the click returns.
        await page.waitForFunction(([selector, text]) => document.querySelector(selector)?.textContent === text, [`${figure} output`, expected] as const, { timeout: 5000 }).catch(() => {});
        assert.equal(await readout.textContent(), expected);
        assert.deepEqual(await page.locator(`${figure} .glyph-label`).allTextContents(), ['bitmap 16 × 16', 'distance 16 × 16']);
    });

    test('the slider zooms by keyboard, and so do + and − on the focused picture', async () => {
        await setWidgetState(page, WIDGET, { zoom: 1.25, cx: 0.5, cy: 0.5 });
        await page.locator(`${figure} input[type="range"]`).focus();
        await page.keyboard.press('End');
        // The slider moves in steps of 0.01 in log10(zoom), so its end is the last step below 24.
        const top = Number((await widgetState(page, WIDGET)).zoom);
        assert.ok(top > 24 / 10 ** 0.01 && top <= 24, `End gives zoom ${top}`);
        await page.locator(`${figure} canvas`).focus();
        await page.keyboard.press('-');
        assert.ok(Math.abs(Number((await widgetState(page, WIDGET)).zoom) - top / 1.25) < 1e-9);
        await page.keyboard.press('+');
        await page.keyboard.press('+');
        assert.equal((await widgetState(page, WIDGET)).zoom, 24, 'the keys stop at the top of the range');
        await page.keyboard.press('ArrowRight');
        const state = await widgetState(page, WIDGET);
        assert.ok(Math.abs(Number(state.cx) - (0.5 + 0.1 / 24)) < 1e-9, JSON.stringify(state));
    });

    test('the wheel zooms about the pointer, which keeps the same texture point under it', async () => {
        const { box, offset, point: before } = await aimAt(page, 2, [0.8, 0.3]);
        await page.mouse.wheel(0, -200);
        await page.waitForFunction((sel) => window.signedDistance.widgets.get(document.querySelector<HTMLElement>(sel)!)!.state.zoom !== 2, figure);
        const state = await widgetState(page, WIDGET);
        assert.ok(Number(state.zoom) > 2.5, JSON.stringify(state));
        const afterZoom = pointerToGlyph(offset, box.size, viewOf(state));
        assert.ok(Math.hypot(afterZoom[0] - before[0], afterZoom[1] - before[1]) < 1e-6, `${before} → ${afterZoom}`);
    });

    test('a mouse drag moves the picture with the pointer', async () => {
        const { box, offset: from, point: grabbed } = await aimAt(page, 4, [0.3, 0.5]);
        await page.mouse.down();
        await page.mouse.move(box.x + from[0] - 40, box.y + from[1] + 30, { steps: 5 });
        await page.mouse.up();
        const landed = pointerToGlyph([from[0] - 40, from[1] + 30], box.size, viewOf(await widgetState(page, WIDGET)));
        assert.ok(Math.hypot(landed[0] - grabbed[0], landed[1] - grabbed[1]) < 1e-6, `${grabbed} → ${landed}`);
    });

    test('dragged far past the letter, the view stops at the texture\'s edge, and Re-centre shows the whole letter again', async () => {
        const { box, offset: from } = await aimAt(page, 3, [0.2, 0.2]);
        await page.mouse.down();
        // Nearly the canvas's width and height: at 3× each panel's centre would move over a texture's width away.
        await page.mouse.move(box.x + from[0] + 0.75 * box.width, box.y + from[1] + 0.75 * box.height, { steps: 8 });
        await page.mouse.up();
        const dragged = await widgetState(page, WIDGET);
        const centre = [dragged.cx as number, dragged.cy as number];
        assert.ok(centre.every((c) => c >= 0 && c <= 1) && centre.some((c) => c === 0 || c === 1), JSON.stringify(dragged));
        await page.locator(figure).getByRole('button', { name: 'Re-centre' }).click();
        const { zoom, cx, cy } = await widgetState(page, WIDGET);
        assert.deepEqual({ zoom, cx, cy }, { zoom: 1.25, cx: 0.5, cy: 0.5 });
    });

    test('a two-finger pinch zooms by the fingers\' spread', async () => {
        await setWidgetState(page, WIDGET, { zoom: 2, cx: 0.5, cy: 0.5 });
        const box = await canvasBox(page);
        const cdp = await page.context().newCDPSession(page);
        await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 2 });
        const middle = [box.x + box.width * 0.75, box.y + box.height * 0.5];
        const fingers = (spread: number) => [{ x: middle[0] - spread, y: middle[1], id: 1 }, { x: middle[0] + spread, y: middle[1], id: 2 }];
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: fingers(30) });
        for (let spread = 40; spread <= 90; spread += 10) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: fingers(spread) });
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
        await cdp.detach();
        const zoom = Number((await widgetState(page, WIDGET)).zoom);
        assert.ok(Math.abs(zoom - 2 * 3) < 0.05, `zoom ${zoom}, expected 6 for a spread from 60 to 180 px`);
    });

    test('nothing draws while the figure is idle, and a lost context comes back with the same pixels', async () => {
        await setWidgetState(page, WIDGET, { zoom: 3, effect: 'glow' });
        await page.waitForTimeout(200);
        await page.evaluate(countDrawCalls);
        const draws = await drawCallsDuring(page, 1000);
        assert.equal(draws, 0);
        const before = await renderWidget(page, WIDGET, 96, 64);
        await loseAndRestore(page, figure);
        assert.deepEqual((await renderWidget(page, WIDGET, 96, 64)).data, before.data);
    });

    test('a permalink restores zoom, view, effect and size; a malformed one gives the defaults', async () => {
        await setWidgetState(page, WIDGET, { zoom: 5.5, cx: 0.4, cy: 0.6, effect: 'shadow', size: '32', letter: 'R' });
        await page.locator(figure).getByRole('button', { name: 'Copy link' }).click();
        const url = page.url();
        assert.match(url, /#live-glyph\?zoom=5\.5&cx=0\.4&cy=0\.6&effect=shadow&size=32&letter=R$/);
        for (const [hash, expected] of [[url.split('#')[1], { zoom: 5.5, cx: 0.4, cy: 0.6, effect: 'shadow', size: '32', letter: 'R' }],
            ['live-glyph?zoom=1e9&effect=<b>&size=7&cx=NaN', { zoom: 24, cx: 0.5, cy: 0.5, effect: 'plain', size: '64', letter: 'g' }]] as const) {
            const opened = await openLiveGlyph(session, `#${hash}`);
            assert.deepEqual(await widgetState(opened.page, WIDGET), expected, hash);
            assert.deepEqual(opened.problems.console.slice(opened.consoleAtLoad), [], hash);
            await opened.page.close();
        }
    });

    test('using the figure logged nothing to the console', () => {
        assert.deepEqual(problems.console.slice(consoleAtLoad), []);
    });
});

describeWithSite('live glyph without WebGL2', 'no-webgl', (session) => {
    test('the figure shows a note and the twin\'s still, pixel for pixel', async () => {
        const { page, problems, consoleAtLoad } = await openLiveGlyph(session, '#live-glyph?effect=outline&zoom=3&cx=0.6&cy=0.7');
        assert.equal(await page.locator(figure).getAttribute('data-state'), 'no-webgl2');
        assert.match(await page.locator(`${figure} .stage-note`).textContent() ?? '', /WebGL2/);
        await useRingGlyph(page);
        const still = await pagePicture(page, (selector) => {
            const canvas = document.querySelector<HTMLCanvasElement>(`${selector} canvas`)!;
            return canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
        }, figure);
        const view: GlyphView = { center: [0.6, 0.7], zoom: 3 };
        const texture = buildGlyphTexture(ring, 64);
        const twin = twinImage(still.width, still.height, (c, res) => liveGlyphColor(c, res, view, texture, 'outline'));
        const result = compareImages(still, twin, { channel: 1, outlierShare: 0 });
        assert.ok(result.ok, result.message);
        assert.ok(new Set(still.data.filter((_, i) => i % 4 === 0)).size > 16, 'the still is blank');
        assert.deepEqual(problems.console.slice(consoleAtLoad), []);
        await page.close();
    });
});
