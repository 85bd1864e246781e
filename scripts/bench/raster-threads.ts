// Why this machine draws the same frame at one of two speeds: the same bare frame timed in browsers
// whose llvmpipe rasterizes with one thread, with its default (a thread per core) and with one more
// than the cores. One thread draws every frame at the slower speed; with a thread per core the frame
// is drawn at the faster speed when the threads share out its tiles and at the slower one when one
// thread draws nearly all of them; one more thread than the cores makes most frames fast.
import { cpus } from 'node:os';
import { launch, openPage } from '../../tests/helpers/browser.ts';
import { installBare, installKnob } from './in-page.ts';
import { bareRequest, bringOnScreen, frame, prepareWidget } from './widgets.ts';
import { median, quantile } from './stats.ts';

/** The figure whose bare frame is timed: a cheap one (about 2.3 ms), where the two speeds stand far apart. */
const PAGE = 'levels/2-algebra.html';
const FIGURE = 'smooth-union';
export const THREAD_FRAMES = 150;

/** threads: the LP_NUM_THREADS the browser ran with, null for llvmpipe's default. */
export type ThreadSpeedRow = { threads: number | null; p10: number; p50: number; p90: number; fastShare: number };
export type ThreadSpeeds = { page: string; figure: string; cores: number; frames: number; cutMs: number; rows: ThreadSpeedRow[] };

async function timeWithThreads(siteUrl: string, threads: number | null): Promise<number[]> {
    const browser = await launch('llvmpipe', [], threads === null ? {} : { LP_NUM_THREADS: String(threads) });
    try {
        const { page, problems } = await openPage(browser, siteUrl + PAGE);
        const figure = page.locator(`figure[data-widget="${FIGURE}"]`);
        if (!(await bringOnScreen(page, figure))) throw new Error(`${PAGE}: ${FIGURE} did not come on screen`);
        // The widget rows' own bare frame (./in-page.ts), so both speak of the same frame.
        await figure.evaluate(installKnob as (node: Element) => string);
        await page.evaluate(installBare, bareRequest(await prepareWidget(figure), false));
        const times: number[] = [];
        for (let i = 0; i < THREAD_FRAMES; i++) times.push((await frame(page, 'bare')).frameMs);
        if (problems.console.length > 0) throw new Error(`${PAGE} logged: ${problems.console.join('; ')}`);
        return times;
    } finally {
        await browser.close();
    }
}

/**
 * The bare frame's times with one rasterizer thread, the default and one more than the cores. A frame counts as
 * fast below the midpoint between the one-thread median (every frame slow) and the most-threads 10th percentile.
 */
export async function measureRasterThreads(siteUrl: string): Promise<ThreadSpeeds> {
    const cores = cpus().length;
    const settings = [1, null, cores + 1];
    const times = new Map<number | null, number[]>();
    for (const threads of settings) times.set(threads, await timeWithThreads(siteUrl, threads));
    const cutMs = (median(times.get(1)!) + quantile(times.get(cores + 1)!, 0.1)) / 2;
    const rows = settings.map((threads) => {
        const t = times.get(threads)!;
        return { threads, p10: quantile(t, 0.1), p50: median(t), p90: quantile(t, 0.9), fastShare: t.filter((ms) => ms < cutMs).length / t.length };
    });
    return { page: PAGE, figure: FIGURE, cores, frames: THREAD_FRAMES, cutMs, rows };
}
