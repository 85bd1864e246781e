// The frame-time governor (lib/frame-governor.ts) as the reader meets it: the landing hero playing
// on llvmpipe, its drawing buffer's scale and the interval between its frames, frame by frame,
// against the governor's budget, how often the drawing buffer changed size (each new size reallocates
// it, and the main thread waits for the GPU there), and then held still: the full-resolution frame
// that follows. The first half of the playing frames lets the scale settle.
import type { Browser } from 'playwright-core';
import { openPage } from '../../tests/helpers/browser.ts';
import { GOVERNOR } from '../../lib/frame-governor.ts';
import { median } from './stats.ts';

export const GOVERNOR_FRAMES = 120;
export type GovernorRow = { scale: number; lowestScale: number; intervalMs: number; frames: number; sizeChanges: number; stillMs: number };

export async function measureGovernor(browser: Browser, siteUrl: string): Promise<GovernorRow> {
    const { page, problems } = await openPage(browser, siteUrl + 'index.html');
    try {
        await page.waitForFunction(() => document.querySelector('[data-widget="hero"]')?.getAttribute('data-state') === 'ready');
        const samples = await page.evaluate((count) => new Promise<number[][]>((resolve) => {
            const canvas = document.querySelector<HTMLCanvasElement>('[data-widget="hero"] canvas.stage-canvas')!;
            const out: number[][] = [];
            let last = 0;
            const tick = (now: number) => {
                if (last > 0) out.push([canvas.width / Math.round(canvas.clientWidth * devicePixelRatio), now - last]);
                last = now;
                if (out.length < count) requestAnimationFrame(tick); else resolve(out);
            };
            requestAnimationFrame(tick);
        }), GOVERNOR_FRAMES);
        // Paused, the still is drawn at full resolution: the same frame drawn offscreen at the canvas's
        // full size and read back, which waits for the GPU.
        const stills = await page.evaluate(() => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="hero"]')!;
            const hero = window.signedDistance.widgets.get(figure)!;
            hero.set({ paused: true });
            const canvas = figure.querySelector('canvas')!;
            const [width, height] = [Math.round(canvas.clientWidth * devicePixelRatio), Math.round(canvas.clientHeight * devicePixelRatio)];
            return [0, 1, 2, 3, 4].map(() => {
                const start = performance.now();
                hero.renderPixels(width, height);
                return performance.now() - start;
            });
        });
        if (problems.console.length > 0) throw new Error(`the landing page logged: ${problems.console.join('; ')}`);
        const settled = samples.slice(samples.length / 2);
        const sizeChanges = settled.filter((s, i) => i > 0 && s[0] !== settled[i - 1][0]).length;
        return {
            scale: median(settled.map((s) => s[0])), lowestScale: Math.min(...settled.map((s) => s[0])), intervalMs: median(settled.map((s) => s[1])), frames: settled.length,
            sizeChanges, stillMs: median(stills),
        };
    } finally {
        await page.close();
    }
}

/** At most this many resizes of the drawing buffer in the settled frames: one in ten. */
const MOST_SIZE_CHANGES = GOVERNOR_FRAMES / 2 / 10;

/** The target row: a playing frame within the budget (and its dead band), or the picture at the least scale the governor allows, at a size that holds. */
export function governorTarget(row: GovernorRow): string[] {
    const within = row.intervalMs <= GOVERNOR.budgetMs * (1 + GOVERNOR.deadband);
    const floored = row.scale <= GOVERNOR.minScale + 0.01;
    const steady = row.sizeChanges <= MOST_SIZE_CHANGES;
    return [`the hero playing: frames within ${GOVERNOR.budgetMs} ms (± ${100 * GOVERNOR.deadband} %) or drawn at the governor's least scale ${GOVERNOR.minScale}, the drawing buffer resized at most ${MOST_SIZE_CHANGES} times in ${GOVERNOR_FRAMES / 2} frames`,
        `scale ${row.scale.toFixed(2)} (lowest ${row.lowestScale.toFixed(2)}), ${row.intervalMs.toFixed(1)} ms between frames (medians over the last ${row.frames} of ${2 * row.frames} frames), ` +
        `the drawing buffer resized ${row.sizeChanges} times in them; held still, the full-resolution frame takes ${row.stillMs.toFixed(0)} ms`,
        (within || floored) && steady ? 'met' : '**missed**'];
}
