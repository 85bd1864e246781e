// The frame-time governor in the landing hero on both back ends: while the hero plays the drawing
// buffer stays between the governor's least scale and full size (how far it shrinks depends on the
// machine's speed, which unit tests of lib/frame-governor.ts cover); once paused, one full frame follows.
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
