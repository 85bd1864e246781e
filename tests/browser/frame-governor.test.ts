// The frame-time governor in the landing hero on both back ends: while the hero plays on a software
// rasterizer its full-resolution frames cost far more than 33 ms, so the drawing buffer shrinks (never
// below the governor's least scale); once it is paused, one frame at full resolution follows.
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
    test('playing, the hero is drawn smaller than full resolution, never below the least scale', async () => {
        const { page } = session;
        assert.equal((await widgetState(page, 'hero')).paused, false);
        await page.waitForFunction((selector) => {
            const canvas = document.querySelector<HTMLCanvasElement>(selector)!;
            return canvas.width < 0.9 * Math.round(canvas.clientWidth * devicePixelRatio);
        }, CANVAS, { timeout: 20_000 });
        assert.ok((await bufferScale(page)) >= GOVERNOR.minScale - 0.01, String(await bufferScale(page)));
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
