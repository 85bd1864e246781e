// Drives a mounted widget from a test: set its state, render it offscreen at an exact size, read
// its pixels back (RGBA8 for goldens, RGBA32F for the raw march values of RAW_OUTPUT).
import type { Page } from 'playwright-core';
import type { Rgba } from './images.ts';
import { flipRows } from './images.ts';
import { pageBytes, pageFloats } from './transfer.ts';

export type RawPixels = { width: number; height: number; data: number[] };

// `index` picks the n-th figure of that kind on the page (0 = the first).
export async function setWidgetState(page: Page, widget: string, patch: Record<string, unknown>, index = 0): Promise<void> {
    await page.evaluate(({ widget, patch, index }) => {
        const figure = document.querySelectorAll<HTMLElement>(`figure[data-widget="${widget}"]`)[index];
        window.signedDistance.widgets.get(figure)!.set(patch);
    }, { widget, patch, index });
}

/** Renders the widget at exactly width × height and returns top-down RGBA8. */
export async function renderWidget(page: Page, widget: string, width: number, height: number, index = 0): Promise<Rgba> {
    const data = await pageBytes(page, ({ widget, width, height, index }) => {
        const figure = document.querySelectorAll<HTMLElement>(`figure[data-widget="${widget}"]`)[index];
        return window.signedDistance.widgets.get(figure)!.renderPixels(width, height).data as Uint8Array;
    }, { widget, width, height, index });
    return flipRows({ width, height, data });
}

/** Renders the widget's RAW_OUTPUT variant into a float target; rows bottom-up, as gl_FragCoord counts. */
export async function renderRaw(page: Page, widget: string, width: number, height: number): Promise<RawPixels> {
    const data = await pageFloats(page, ({ widget, width, height }) => {
        const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
        return window.signedDistance.widgets.get(figure)!.renderPixels(width, height, { float: true, defines: { RAW_OUTPUT: true } }).data as Float32Array;
    }, { widget, width, height });
    return { width, height, data };
}
