// Counting the shaders a page compiles from now on: a knob that only changes a uniform must compile none.
import type { Page } from 'playwright-core';

type Counted = Window & { shaderCompiles?: number; countingCompiles?: boolean };

/** Starts (or restarts) the count at zero; returns a function that reads it. */
export async function countCompiles(page: Page): Promise<() => Promise<number>> {
    await page.evaluate(() => {
        const counted = window as Counted;
        counted.shaderCompiles = 0;
        if (counted.countingCompiles) return;
        counted.countingCompiles = true;
        const compile = WebGL2RenderingContext.prototype.compileShader;
        WebGL2RenderingContext.prototype.compileShader = function (shader) {
            counted.shaderCompiles!++;
            compile.call(this, shader);
        };
    });
    return () => page.evaluate(() => (window as Counted).shaderCompiles ?? 0);
}
