// Why this machine draws the same frame at one of two speeds: the same bare frame timed in browsers
// whose llvmpipe rasterizes with one thread, with its default (a thread per core) and with one more
// than the cores. One thread draws every frame at the slower speed; with a thread per core the frame
// is drawn at the faster speed when the threads share out its tiles and at the slower one when one
// thread draws nearly all of them; one more thread than the cores makes most frames fast.
import { cpus } from 'node:os';
import { launch, openPage } from '../../tests/helpers/browser.ts';
import { median, quantile } from './widgets.ts';

/** The figure whose bare frame is timed: a cheap one (about 2.3 ms), where the two speeds stand far apart. */
const PAGE = 'levels/2-algebra.html';
const FIGURE = 'smooth-union';
export const THREAD_FRAMES = 150;

/** threads: the LP_NUM_THREADS the browser ran with, null for llvmpipe's default. */
export type ThreadSpeedRow = { threads: number | null; p10: number; p50: number; p90: number; fastShare: number };
export type ThreadSpeeds = { page: string; figure: string; cores: number; frames: number; cutMs: number; rows: ThreadSpeedRow[] };

/** In the page (self-contained): the figure's last program drawn once more and read back, timed from a marker callback, after two idle frames; `count` times. */
async function bareFrames([figureName, count]: readonly [string, number]): Promise<number[]> {
    const canvas = document.querySelector<HTMLCanvasElement>(`figure[data-widget="${figureName}"] canvas`)!;
    const gl = canvas.getContext('webgl2')!;
    const program = gl.getParameter(gl.CURRENT_PROGRAM) as WebGLProgram;
    const pixel = new Uint8Array(4);
    const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
    const times: number[] = [];
    for (let i = 0; i < count; i++) {
        await nextFrame();
        await nextFrame();
        let start = 0;
        requestAnimationFrame(() => { start = performance.now(); });
        times.push(await new Promise<number>((resolve) => requestAnimationFrame(() => {
            gl.useProgram(program);
            gl.drawArrays(gl.TRIANGLES, 0, 3);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            resolve(performance.now() - start);
        })));
    }
    return times;
}

async function timeWithThreads(siteUrl: string, threads: number | null): Promise<number[]> {
    const browser = await launch('llvmpipe', [], threads === null ? {} : { LP_NUM_THREADS: String(threads) });
    try {
        const { page, problems } = await openPage(browser, siteUrl + PAGE);
        const figure = page.locator(`figure[data-widget="${FIGURE}"]`);
        await figure.scrollIntoViewIfNeeded();
        await page.waitForFunction((node) => node?.getAttribute('data-state') === 'ready', await figure.elementHandle());
        const times = await page.evaluate(bareFrames, [FIGURE, THREAD_FRAMES] as const);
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
