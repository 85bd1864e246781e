// The benchmark's widget rows: every figure[data-widget] of the built pages, its frame time against
// a bare page (tests/pages/bare.html) running the same composed shader at the same size, its
// compile-and-link time and composed source lines, and where its RAW_OUTPUT writes (t, steps,
// status), the share of exhausted rays at its default knobs.
import type { Browser, Page } from 'playwright-core';
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { openPage, waitForWidgets } from '../../tests/helpers/browser.ts';
import type { BareRequest, BareResult, UniformSnapshot } from '../../tests/pages/bare.ts';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';
import { composeShader } from '../../lib/glsl/compose.ts';

export const WIDGET_FRAMES = 40;

export type WidgetRow = {
    page: string; widget: string; width: number; height: number;
    widgetMs: number; bareMs: number; ratio: number; compileMs: number; sourceLines: number;
    /** Share of out-of-steps rays in the RAW_OUTPUT readback, or null when the widget has none. */
    exhaustedShare: number | null;
};

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

export function builtPages(dist: string): string[] {
    return ['index.html', ...readdirSync(join(dist, 'levels')).filter((f) => f.endsWith('.html')).map((f) => `levels/${f}`)];
}

type Measured = { name: string; width: number; height: number; frameMs: number[]; fragment: string; uniforms: UniformSnapshot[]; exhaustedShare: number | null };

/** Times each widget of the page on its own canvas: a forced frame, then a one-pixel readback that waits for it. */
async function measurePage(page: Page): Promise<Measured[]> {
    return page.evaluate((frames) => {
        const out: Measured[] = [];
        for (const figure of document.querySelectorAll<HTMLElement>('figure[data-widget]')) {
            const widget = window.signedDistance.widgets.get(figure);
            const canvas = figure.querySelector('canvas');
            if (!widget || !canvas) continue;
            const gl = canvas.getContext('webgl2')!;
            const pixel = new Uint8Array(4);
            const frameMs: number[] = [];
            widget.snapshot(() => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel));
            for (let i = 0; i < frames; i++) {
                const start = performance.now();
                widget.snapshot(() => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel));
                frameMs.push(performance.now() - start);
            }
            const program = gl.getParameter(gl.CURRENT_PROGRAM) as WebGLProgram;
            const uniforms: UniformSnapshot[] = [];
            const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
            for (let i = 0; i < count; i++) {
                const info = gl.getActiveUniform(program, i)!;
                const value = gl.getUniform(program, gl.getUniformLocation(program, info.name)!);
                uniforms.push({ name: info.name, type: info.type, value: typeof value === 'number' || typeof value === 'boolean' ? [Number(value)] : Array.from(value as ArrayLike<number>) });
            }
            let exhaustedShare: number | null = null;
            try {
                const raw = widget.renderPixels(gl.drawingBufferWidth, gl.drawingBufferHeight, { float: true, defines: { RAW_OUTPUT: true } }).data;
                let marched = 0;
                let exhausted = 0;
                for (let i = 0; i < raw.length; i += 4) {
                    const status = raw[i + 2];
                    if (![1, 2, 3].includes(status) || !Number.isInteger(raw[i + 1])) continue;
                    marched++;
                    if (status === 3) exhausted++;
                }
                exhaustedShare = marched > 0 ? exhausted / marched : null;
            } catch {
                exhaustedShare = null; // the widget has no RAW_OUTPUT variant
            }
            out.push({ name: figure.dataset.widget ?? '', width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, frameMs, fragment: widget.source?.source ?? '', uniforms, exhaustedShare });
        }
        return out;
    }, WIDGET_FRAMES);
}

export async function measureWidgets(browser: Browser, siteUrl: string, pagesUrl: string, pages: string[], log: (line: string) => void): Promise<WidgetRow[]> {
    const rows: WidgetRow[] = [];
    const vertex = composeShader(fullscreenVertex).source;
    for (const path of pages) {
        const { page } = await openPage(browser, siteUrl + path);
        await waitForWidgets(page);
        const measured = await measurePage(page);
        await page.close();
        for (const widget of measured) {
            const { page: bare } = await openPage(browser, pagesUrl + 'bare.html');
            await bare.waitForFunction(() => typeof window.bareFrames === 'function');
            const request: BareRequest = { vertex, fragment: widget.fragment, uniforms: widget.uniforms, width: widget.width, height: widget.height, frames: WIDGET_FRAMES };
            const result: BareResult = await bare.evaluate((r) => window.bareFrames(r), request);
            await bare.close();
            const widgetMs = median(widget.frameMs);
            const bareMs = median(result.frameMs);
            rows.push({
                page: path, widget: widget.name, width: widget.width, height: widget.height, widgetMs, bareMs, ratio: widgetMs / bareMs,
                compileMs: result.compileMs, sourceLines: widget.fragment.split('\n').length - 1, exhaustedShare: widget.exhaustedShare,
            });
            log(`  ${path} ${widget.name}: ${widgetMs.toFixed(2)} ms against ${bareMs.toFixed(2)} ms bare`);
        }
    }
    return rows;
}
