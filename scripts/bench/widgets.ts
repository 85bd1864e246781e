// The benchmark's widget rows: every figure[data-widget] of the built pages, its whole frame as the
// reader gets it (after a real input event on a knob, overlays and readouts included) against a
// bare canvas in the same page replaying its program, uniforms and buffer size (scripts/bench/in-page.ts),
// interleaved over repeated runs; the suspects of a slow frame timed alone; its compile-and-link
// time, composed source lines and, where its RAW_OUTPUT writes (t, steps, status), exhausted rays.
import type { Browser, Locator, Page } from 'playwright-core';
import { openPage } from '../../tests/helpers/browser.ts';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';
import { composeShader } from '../../lib/glsl/compose.ts';
import { type BareRequest, type FrameSample, type UniformSnapshot, installBare, installKnob, timeSuspects, timedFrame } from './in-page.ts';
import { allocatedBytes } from './allocations.ts';

export const RUNS = 5;
export const PAIRS_PER_RUN = 6;
/** Knob moves over which each suspect and the allocations are timed. */
export const SUSPECT_MOVES = 8;
/** A widget frame this much cheaper than its own shader alone means the baseline is broken, not the widget fast. */
export const BROKEN_BASELINE_RATIO = 0.9;

export type WidgetRow = {
    page: string; widget: string; width: number; height: number; knob: string;
    widgetMs: number; bareMs: number; ratio: number; ratioLow: number; ratioHigh: number;
    handlerMs: number; beforeDrawMs: number; forcedLayoutMs: number; cleanReadMs: number; lookupMs: number;
    /** JS heap bytes allocated per widget frame beyond a bare frame's, from the sampling heap profiler. */
    bytesPerFrame: number;
    /** Timed widget frames in which the knob's input led to no draw call. */
    undrawn: number;
    compileMs: number; sourceLines: number;
    /** Share of out-of-steps rays in the RAW_OUTPUT readback, or null when the widget has none. */
    exhaustedShare: number | null;
};

export const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

type Prepared = { name: string; width: number; height: number; rect: BareRequest['rect']; fragment: string; uniforms: UniformSnapshot[]; exhaustedShare: number | null };

/** Brings the widget on screen and reads what its bare canvas needs: size, source, uniform values. */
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
        const { left, top, width, height } = canvas.getBoundingClientRect();
        return { name: (node as HTMLElement).dataset.widget ?? '', width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, rect: { left, top, width, height }, fragment: widget.source?.source ?? '', uniforms, exhaustedShare };
    });
}

const frame = (page: Page, which: 'widget' | 'bare'): Promise<FrameSample> => page.evaluate(timedFrame, which);

/** RUNS runs of PAIRS_PER_RUN widget and bare frames, the order within a pair alternating. */
async function interleavedRuns(page: Page): Promise<{ widget: FrameSample[]; bare: FrameSample[]; ratios: number[] }> {
    const all = { widget: [] as FrameSample[], bare: [] as FrameSample[], ratios: [] as number[] };
    for (let warm = 0; warm < 3; warm++) {
        await frame(page, 'widget');
        await frame(page, 'bare');
    }
    for (let run = 0; run < RUNS; run++) {
        const widget: FrameSample[] = [];
        const bare: FrameSample[] = [];
        for (let pair = 0; pair < PAIRS_PER_RUN; pair++) {
            if (pair % 2 === 0) { widget.push(await frame(page, 'widget')); bare.push(await frame(page, 'bare')); }
            else { bare.push(await frame(page, 'bare')); widget.push(await frame(page, 'widget')); }
        }
        all.ratios.push(median(widget.map((s) => s.frameMs)) / median(bare.map((s) => s.frameMs)));
        all.widget.push(...widget);
        all.bare.push(...bare);
    }
    return all;
}

export async function measureWidgets(browser: Browser, siteUrl: string, pages: string[], log: (line: string) => void): Promise<WidgetRow[]> {
    const rows: WidgetRow[] = [];
    const vertex = composeShader(fullscreenVertex).source;
    for (const path of pages) {
        const { page } = await openPage(browser, siteUrl + path);
        // An animating widget (the landing hero) would draw its own frames between the timed ones; hold it still.
        await page.emulateMedia({ reducedMotion: 'reduce' });
        const figures = page.locator('figure[data-widget]');
        for (let i = 0; i < (await figures.count()); i++) {
            const figure = figures.nth(i);
            if (!(await prepareWidget(page, figure))) continue;
            const knob = await figure.evaluate(installKnob as (node: Element) => string);
            const widget = (await prepareWidget(page, figure))!;
            const compileMs = await page.evaluate(installBare, { vertex, fragment: widget.fragment, uniforms: widget.uniforms, width: widget.width, height: widget.height, rect: widget.rect });
            const { widget: w, bare: b, ratios } = await interleavedRuns(page);
            const suspects = await page.evaluate(timeSuspects, SUSPECT_MOVES);
            const bytesPerFrame = Math.max(0, (await allocatedBytes(page, () => frame(page, 'widget'), SUSPECT_MOVES)) - (await allocatedBytes(page, () => frame(page, 'bare'), SUSPECT_MOVES)));
            const row: WidgetRow = {
                page: path, widget: widget.name, width: widget.width, height: widget.height, knob,
                widgetMs: median(w.map((s) => s.frameMs)), bareMs: median(b.map((s) => s.frameMs)),
                ratio: median(ratios), ratioLow: Math.min(...ratios), ratioHigh: Math.max(...ratios),
                handlerMs: median(w.map((s) => s.handlerMs)), beforeDrawMs: median(w.map((s) => s.beforeDrawMs)),
                forcedLayoutMs: median(suspects.forcedLayoutMs), cleanReadMs: median(suspects.cleanReadMs), lookupMs: median(suspects.lookupMs),
                bytesPerFrame, undrawn: w.filter((s) => !s.drew).length, compileMs, sourceLines: widget.fragment.split('\n').length - 1, exhaustedShare: widget.exhaustedShare,
            };
            rows.push(row);
            log(`  ${path} ${row.widget}: ${row.widgetMs.toFixed(2)} ms against ${row.bareMs.toFixed(2)} ms bare, ${row.ratio.toFixed(2)}× (${row.ratioLow.toFixed(2)}–${row.ratioHigh.toFixed(2)})`);
        }
        await page.close();
    }
    return rows;
}
