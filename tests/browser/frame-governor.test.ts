// The frame-time governor in the landing hero on both back ends: while the hero plays the drawing
// buffer stays between the governor's least scale and full size (how far it shrinks depends on the
// machine's speed, which unit tests of lib/frame-governor.ts cover) and keeps its size frame after
// frame; once paused, one full frame follows.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { forEachBackend } from '../helpers/suite.ts';
import { widgetState } from '../helpers/plane.ts';
import { GOVERNOR } from '../../lib/frame-governor.ts';

const CANVAS = '[data-widget="hero"] canvas.stage-canvas';

/** The drawing buffer's width over the full one (CSS width × devicePixelRatio). */
function bufferScale(page: Page): Promise<number> {
    return page.locator(CANVAS).evaluate((canvas: HTMLCanvasElement) => canvas.width / Math.round(canvas.clientWidth * devicePixelRatio));
}

forEachBackend('frame-time governor in the hero', 'index.html', (session) => {
    test('playing, the hero is drawn between the least scale and full resolution, frame after frame', async () => {
        const { page } = session;
        assert.equal((await widgetState(page, 'hero')).paused, false);
        for (let frame = 0; frame < 20; frame++) {
            await page.evaluate(() => new Promise(requestAnimationFrame));
            const scale = await bufferScale(page);
            assert.ok(scale >= GOVERNOR.minScale - 0.01 && scale <= 1, String(scale));
        }
    });

    test('playing, the drawing buffer keeps its size: it is resized in few of 60 frames, not in most', async () => {
        const { page } = session;
        const widths = await page.locator(CANVAS).evaluate((canvas: HTMLCanvasElement) => new Promise<number[]>((resolve) => {
            const seen: number[] = [];
            const tick = () => {
                seen.push(canvas.width);
                if (seen.length < 90) requestAnimationFrame(tick); else resolve(seen.slice(30)); // the first 30 let the scale settle
            };
            requestAnimationFrame(tick);
        }));
        const resizes = widths.filter((width, i) => i > 0 && width !== widths[i - 1]).length;
        assert.ok(resizes <= 8, `resized ${resizes} times: ${widths.join(' ')}`);
    });

    test('paused, the next frame is drawn at full resolution', async () => {
        const { page } = session;
        await page.getByRole('button', { name: 'pause the animation' }).click();
        await page.waitForFunction((selector) => {
            const canvas = document.querySelector<HTMLCanvasElement>(selector)!;
            return canvas.width === Math.round(canvas.clientWidth * devicePixelRatio) && canvas.height === Math.round(canvas.clientHeight * devicePixelRatio);
        }, CANVAS, { timeout: 10_000 });
        assert.equal((await widgetState(page, 'hero')).paused, true);
        assert.deepEqual(session.problems.console, []);
    });
});
