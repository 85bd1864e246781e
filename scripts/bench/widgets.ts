// The benchmark's widget rows: every figure[data-widget] of the built pages, its frame time against
// a bare page (tests/pages/bare.html) running the same composed shader at the same size, its
// compile-and-link time and composed source lines, and where its RAW_OUTPUT writes (t, steps,
// status), the share of exhausted rays at its default knobs.
import type { Browser, Locator, Page } from 'playwright-core';
import { openPage } from '../../tests/helpers/browser.ts';
import type { BareRequest, UniformSnapshot } from '../../tests/pages/bare.ts';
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

type Prepared = { name: string; width: number; height: number; fragment: string; uniforms: UniformSnapshot[]; exhaustedShare: number | null };

/** One frame of the widget on its own canvas: a forced frame, then a one-pixel readback that waits for it. */
function widgetFrame(figure: Locator): Promise<number> {
    return figure.evaluate((node) => {
        const widget = window.signedDistance.widgets.get(node as HTMLElement)!;
        const gl = node.querySelector('canvas')!.getContext('webgl2')!;
        const pixel = new Uint8Array(4);
        const start = performance.now();
        widget.snapshot(() => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel));
        return performance.now() - start;
    });
}

/** Brings the widget on screen and reads what its bare page needs: size, source, uniform values. */
async function prepareWidget(page: Page, figure: Locator): Promise<Prepared | null> {
    // Off-screen widgets may have handed their context back to the page's budget: bring this one on screen.
    await figure.scrollIntoViewIfNeeded();
    await page.waitForFunction((node) => node?.getAttribute('data-state') === 'ready', await figure.elementHandle(), { timeout: 20_000 });
    return figure.evaluate((node) => {
        const widget = window.signedDistance.widgets.get(node as HTMLElement);
        const canvas = node.querySelector('canvas');
        if (!widget || !canvas) return null;
        const gl = canvas.getContext('webgl2')!;
        widget.snapshot(() => undefined);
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
        return { name: (node as HTMLElement).dataset.widget ?? '', width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, fragment: widget.source?.source ?? '', uniforms, exhaustedShare };
    });
}

export async function measureWidgets(browser: Browser, siteUrl: string, pagesUrl: string, pages: string[], log: (line: string) => void): Promise<WidgetRow[]> {
    const rows: WidgetRow[] = [];
    const vertex = composeShader(fullscreenVertex).source;
    const { page: bare } = await openPage(browser, pagesUrl + 'bare.html');
    await bare.waitForFunction(() => typeof window.bareSetup === 'function');
    for (const path of pages) {
        const { page } = await openPage(browser, siteUrl + path);
        // An animating widget (the landing hero) would draw its own frames between the timed ones; hold it still.
        await page.emulateMedia({ reducedMotion: 'reduce' });
        const figures = page.locator('figure[data-widget]');
        for (let i = 0; i < (await figures.count()); i++) {
            const figure = figures.nth(i);
            const widget = await prepareWidget(page, figure);
            if (!widget) continue;
            const request: BareRequest = { vertex, fragment: widget.fragment, uniforms: widget.uniforms, width: widget.width, height: widget.height };
            const compileMs = await bare.evaluate((r) => window.bareSetup(r), request);
            // Widget and bare frames alternate, so a load that comes and goes falls on both alike.
            const widgetMs: number[] = [];
            const bareMs: number[] = [];
            for (let frame = -1; frame < WIDGET_FRAMES; frame++) {
                const a = await widgetFrame(figure);
                const b = await bare.evaluate(() => window.bareFrame());
                if (frame < 0) continue;
                widgetMs.push(a);
                bareMs.push(b);
            }
            const [w, b] = [median(widgetMs), median(bareMs)];
            rows.push({
                page: path, widget: widget.name, width: widget.width, height: widget.height, widgetMs: w, bareMs: b, ratio: w / b,
                compileMs, sourceLines: widget.fragment.split('\n').length - 1, exhaustedShare: widget.exhaustedShare,
            });
            log(`  ${path} ${widget.name}: ${w.toFixed(2)} ms against ${b.toFixed(2)} ms bare`);
        }
        await page.close();
    }
    await bare.close();
    return rows;
}
