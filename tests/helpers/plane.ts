// Drives the flat figures of Levels 1–2 from a test: their float readback against a twin at pixel
// centres, and pointer, touch and keyboard input at field coordinates through lib/plane.ts.
import type { Page } from 'playwright-core';
import { renderRaw } from './widgets.ts';
import { nextFrame } from './browser.ts';
import { onBorder } from './twin-compare.ts';
import type { Rgba } from './images.ts';
import { planeToPointer } from '../../lib/plane.ts';
import type { Vec2 } from '../../lib/vec.ts';

export type TwinReport = { compared: number; masked: number; worst: number; worstAt: string };

/**
 * Compares one channel of the widget's RAW_OUTPUT with `expected(fragCoord, resolution)`. A pixel is
 * masked when the twin jumps by more than `jump` to a neighbour (a border where float32 and float64
 * may fall on different sides).
 */
export async function compareChannel(
    page: Page, widget: string, width: number, height: number, channel: number,
    expected: (fragCoord: Vec2, resolution: Vec2) => number, jump = Infinity,
): Promise<TwinReport> {
    const raw = await renderRaw(page, widget, width, height);
    const twin = new Float64Array(width * height);
    for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) twin[y * width + x] = expected([x + 0.5, y + 0.5], [width, height]);
    const report: TwinReport = { compared: 0, masked: 0, worst: 0, worstAt: '' };
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const i = y * width + x;
            if (onBorder(width, height, x, y, (nx, ny) => Math.abs(twin[ny * width + nx] - twin[i]) > jump)) {
                report.masked++;
                continue;
            }
            report.compared++;
            const error = Math.abs(raw.data[i * 4 + channel] - twin[i]);
            if (!(error <= report.worst)) {
                report.worst = error;
                report.worstAt = `(${x}, ${y}): GPU ${raw.data[i * 4 + channel]}, twin ${twin[i]}`;
            }
        }
    }
    return report;
}

/** Where a field point is on the page, in CSS pixels, for a figure showing ±halfHeight vertically. */
export async function pagePoint(page: Page, widget: string, point: Vec2, halfHeight: number): Promise<Vec2> {
    const canvas = page.locator(`[data-widget="${widget}"] canvas`);
    await canvas.scrollIntoViewIfNeeded();
    const box = (await canvas.boundingBox())!;
    const [x, y] = planeToPointer(point, [box.width, box.height], halfHeight);
    return [box.x + x, box.y + y];
}

/** Drags with the mouse from one field point to another, in small moves. */
export async function mouseDrag(page: Page, widget: string, from: Vec2, to: Vec2, halfHeight: number): Promise<void> {
    const start = await pagePoint(page, widget, from, halfHeight);
    const end = await pagePoint(page, widget, to, halfHeight);
    await page.mouse.move(...start);
    await page.mouse.down();
    await page.mouse.move(...end, { steps: 6 });
    await page.mouse.up();
}

/** Drags with a finger (real touch input through the DevTools protocol) from one field point to another. */
export async function touchDrag(page: Page, widget: string, from: Vec2, to: Vec2, halfHeight: number): Promise<void> {
    const start = await pagePoint(page, widget, from, halfHeight);
    const end = await pagePoint(page, widget, to, halfHeight);
    const session = await page.context().newCDPSession(page);
    await session.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 1 });
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: start[0], y: start[1] }] });
    for (let i = 1; i <= 6; i++) {
        const t = i / 6;
        const point = { x: start[0] + (end[0] - start[0]) * t, y: start[1] + (end[1] - start[1]) * t };
        await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [point] });
    }
    await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await session.detach();
}

/** The widget's current state, as its figure holds it, once the frame that shows it has run. */
export async function widgetState(page: Page, widget: string): Promise<Record<string, unknown>> {
    await nextFrame(page);
    return page.evaluate((widget) => {
        const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
        return { ...window.signedDistance.widgets.get(figure)!.state };
    }, widget);
}

/** The composed source the widget runs now, as its code panel shows it. */
export async function widgetSource(page: Page, widget: string): Promise<string> {
    return page.evaluate((widget) => {
        const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
        return window.signedDistance.widgets.get(figure)!.source?.source ?? '';
    }, widget);
}

/** A still painted from a float64 colour function as widgets/base/still.ts paints it, top-down RGBA8. */
export function twinImage(width: number, height: number, colorAt: (fragCoord: Vec2, resolution: Vec2) => readonly number[]): Rgba {
    const data = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const color = colorAt([x + 0.5, height - y - 0.5], [width, height]);
            const i = (y * width + x) * 4;
            for (let c = 0; c < 3; c++) data[i + c] = Math.round(255 * Math.min(1, Math.max(0, color[c])));
            data[i + 3] = 255;
        }
    }
    return { width, height, data };
}
