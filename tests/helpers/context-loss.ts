// What the tests of a figure's life on the GPU share: losing its WebGL context and getting it back,
// and counting the draw calls a page makes while it should be idle.
import type { Page } from 'playwright-core';

/** Loses the context of the index-th figure matching `selector` and restores it; resolves once the figure is ready again. */
export async function loseAndRestore(page: Page, selector: string, index = 0): Promise<void> {
    await page.evaluate(async ({ selector, index }) => {
        const figure = document.querySelectorAll<HTMLElement>(selector)[index];
        const canvas = figure.querySelector('canvas')!;
        const lose = canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
        const lost = new Promise((resolve) => canvas.addEventListener('webglcontextlost', resolve, { once: true }));
        lose.loseContext();
        await lost;
        if (figure.dataset.state !== 'loading') throw new Error(`state ${figure.dataset.state} after the loss`);
        // The browser records whether the loss may be undone only after the event's dispatch returns.
        await new Promise((resolve) => setTimeout(resolve, 0));
        const restored = new Promise((resolve, reject) => {
            canvas.addEventListener('webglcontextrestored', resolve, { once: true });
            setTimeout(() => reject(new Error('the context was not restored within 10 s')), 10_000);
        });
        lose.restoreContext();
        await restored;
    }, { selector, index });
    await page.waitForFunction(({ selector, index }) => document.querySelectorAll<HTMLElement>(selector)[index].dataset.state === 'ready', { selector, index });
}

type Counted = { drawCounter?: { draws: number } };

/** Counts every drawArrays call of the page from now on; run in the page (evaluate, or addInitScript to count from the start). Once is enough. */
export function countDrawCalls(): void {
    const page = window as unknown as Counted;
    if (page.drawCounter) return;
    const counter = (page.drawCounter = { draws: 0 });
    const original = WebGL2RenderingContext.prototype.drawArrays;
    WebGL2RenderingContext.prototype.drawArrays = function (...args) {
        counter.draws++;
        return original.apply(this, args);
    };
}

/** The draw calls the page makes in the next `ms` milliseconds (countDrawCalls must be running). */
export async function drawCallsDuring(page: Page, ms: number): Promise<number> {
    const read = () => page.evaluate(() => (window as unknown as Counted).drawCounter!.draws);
    const start = await read();
    await page.waitForTimeout(ms);
    return (await read()) - start;
}
