// The benchmark's widget rows: every figure[data-widget] of the built pages, its whole frame as the
// reader gets it (after a real input on a knob, overlays and readouts included), the same widget's
// frame forced with no input, and a bare frame drawing the widget's own program object with its uniforms
// and buffer size (scripts/bench/in-page.ts), with one more for each linked figure the input also
// redraws and a repaint of any second picture the widget draws with a program of its own,
// interleaved over repeated runs; a governed widget held
// at the scale its governor settles at while the knob moves (scripts/bench/pin-governor.ts); what an input's paint
// leaves to the next frame; the suspects of a slow frame and a 2D overlay's share, timed alone; its
// compile-and-link time, composed source lines and, where its RAW_OUTPUT writes (t, steps, status), exhausted rays.
import type { Browser, Locator, Page } from 'playwright-core';
import { openPage } from '../../tests/helpers/browser.ts';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';
import { composeShader } from '../../lib/glsl/compose.ts';
import { type BareRequest, type BenchWindow, type FrameKind, type FrameSample, type UniformSnapshot, installBare, installCompanions, installKnob, timedFrame } from './in-page.ts';
import { pinGovernor } from './pin-governor.ts';
import { type OverlayMode, setOverlayMode, timeSuspects } from './suspects.ts';
import { allocatedBytes } from './allocations.ts';
import { seededRandom } from '../../tests/helpers/random.ts';
import { type Interval, median, medianInterval, quantile } from './stats.ts';

export const RUNS = 20;
/** Runs more for a widget whose ratio's interval holds the target after RUNS: the verdict then rests on all of them. */
export const MORE_RUNS = 20;
/** The target: a widget's frame after an input at most this many times its shaders alone. */
export const TARGET_RATIO = 1.1;
/** Rounds per run; each round times one frame of every kind, in an order of its own (inOrderOfRound). */
export const ROUNDS_PER_RUN = 6;
/** Knob moves over which each suspect and the allocations are timed. */
export const SUSPECT_MOVES = 8;
/**
 * The quantile of each kind's frames compared as **fast frames**: this machine draws the same frame at one of two speeds,
 * whatever the page does (llvmpipe's threads sharing the frame or one drawing nearly all of it, ./raster-threads.ts), a fifth
 * to three fifths of them at the faster, so this one lies among those.
 */
export const FAST_QUANTILE = 0.1;
/** A widget frame this much cheaper than its own shader alone means the baseline is broken, not the widget fast. */
export const BROKEN_BASELINE_RATIO = 0.9;
/** Knob moves in a row, one an animation frame, over which a governed widget's scale settles before it is held. */
export const SETTLE_FRAMES = 30;
const KINDS: FrameKind[] = ['input', 'forced', 'bare', 'bare-again', 'after-input', 'after-forced', 'knob-alone'];
/**
 * The kinds in a new order for each round, shuffled (seeded: the same orders in every bench run). A frame leaves
 * after-effects on the next ones, past the idle frames between them: in an order that only turned round by round,
 * each kind mostly came after the same other kind, and two identical input frames of smooth union (2.3 ms) read
 * 0.095 ms apart, two identical forced frames 0.085 ms; shuffled, 0.025 and 0.035 ms (10th percentiles, 150 rounds).
 */
function inOrderOfRound<T>(items: readonly T[], random: () => number): T[] {
    const order = [...items];
    for (let i = order.length - 1; i > 0; i--) {
        const j = Math.floor(random() * (i + 1));
        [order[i], order[j]] = [order[j], order[i]];
    }
    return order;
}
const ORDER_SEED = 13;
/** Input frames timed to find the linked figures an input also redraws, before the bare programs are made. */
const LINK_PROBES = 4;

/** A median of round-by-round ratios over every run, the runs' own lowest and highest, and how well the median is known (stats.ts). */
export type Spread = { median: number; low: number; high: number; interval: Interval };

/** A 2D overlay's share: median input frames and the bare frames after them, per way of drawing the overlay. */
export type OverlayShare = Record<OverlayMode, { inputMs: number; afterMs: number }>;
const OVERLAY_MODES: OverlayMode[] = ['as-drawn', 'left-out', 'every-frame'];

export type WidgetRow = {
    /** The drawing buffer every frame was timed at, and for a governed widget the scale its governor settled at and was held at. */
    page: string; widget: string; width: number; height: number; governedScale: number | null; knob: string;
    /** Median frames of each kind, ms; linkedBareMs every bare program drawn in one frame (null without linked figures). */
    inputMs: number; forcedMs: number; bareMs: number; linkedBareMs: number | null; afterInputMs: number; afterForcedMs: number;
    /** Median input and bare (or linked bare) frames through their paint, ms: to the end of the frame's rendering update on the main thread. */
    inputPaintedMs: number; barePaintedMs: number;
    /** The runs timed: RUNS, or RUNS + MORE_RUNS where the ratio's interval held the target after RUNS. */
    runs: number;
    /**
     * Per run: the reader's frame over what it draws bare (its own shader, and the linked figures' with it), the same through paint,
     * the forced frame over its own shader, and the bare frame over itself (timed as a kind of its own: the noise alone).
     */
    ratio: Spread; paintedRatio: Spread; forcedRatio: Spread; selfRatio: Spread;
    /** FAST_QUANTILE of the input frames over that of the bare (or linked bare) frames, and of the bare frames against themselves. */
    fastRatio: number; fastSelfRatio: number;
    /**
     * Per run: the knob moved with the widget deaf to it, then the bare (or linked bare) frame, over that frame alone (what the browser's
     * own handling of the moved knob costs), and the input frame over it (the widget's own work); the latter at FAST_QUANTILE too.
     */
    knobRatio: Spread; ownRatio: Spread; fastOwnRatio: number;
    handlerMs: number; beforeDrawMs: number; readoutLayoutMs: number; cleanReadMs: number; lookupMs: number;
    /** Median ms of the work an input's handler left to later tasks that its frame waited for (in inputMs too), and the input frames that began before it could be seen. */
    queuedMs: number; queuedUnseen: number;
    /** JS heap bytes allocated per input frame beyond a bare frame's, from the sampling heap profiler. */
    bytesPerFrame: number;
    /** Timed input or forced frames in which the widget's context was lost by the frame's end; of the others, those in which it made no draw call, or drew a buffer of another size than the bare frame's. */
    lost: number; undrawn: number; resized: number;
    /** The errors and warnings the page logged while this widget was measured. */
    logged: string[];
    /** Other figures that drew in at least half the input frames: linked to this one, they redraw with its knob, and their programs are replayed in the linked bare frame. */
    alsoDrawn: string[];
    /** The widget's second pictures with programs of their own (their canvases' classes), repainted in every bare frame and read back in every frame. */
    companions: string[];
    overlay: OverlayShare | null;
    compileMs: number; sourceLines: number;
    /** Share of out-of-steps rays in the RAW_OUTPUT readback, or null when the widget has none. */
    exhaustedShare: number | null;
};

const fastRatio = (a: FrameSample[], b: FrameSample[]) => quantile(a.map((s) => s.frameMs), FAST_QUANTILE) / quantile(b.map((s) => s.frameMs), FAST_QUANTILE);

type Prepared = { name: string; index: number; width: number; height: number; fragment: string; uniforms: UniformSnapshot[]; exhaustedShare: number | null };

/** Brings the widget on screen and waits until it is ready; false for a figure that is no widget. */
export async function bringOnScreen(page: Page, figure: Locator): Promise<boolean> {
    // Off-screen widgets may have handed their context back to the page's budget: bring this one on screen.
    await figure.scrollIntoViewIfNeeded();
    await page.waitForFunction((node) => node?.getAttribute('data-state') === 'ready', await figure.elementHandle(), { timeout: 20_000 });
    return figure.evaluate((node) => window.signedDistance.widgets.has(node as HTMLElement) && node.querySelector('canvas') !== null);
}

/** Reads what a bare frame needs after one of the widget's own frames: its buffer size, source and uniform values. */
export function prepareWidget(figure: Locator): Promise<Prepared> {
    return figure.evaluate(async (node) => {
        const widget = window.signedDistance.widgets.get(node as HTMLElement)!;
        const canvas = node.querySelector('canvas')!;
        const gl = canvas.getContext('webgl2')!;
        widget.invalidate(); // a frame as any other, at the scale the timed frames are drawn at
        for (let i = 0; i < 2; i++) await new Promise((resolve) => requestAnimationFrame(resolve));
        const program = gl.getParameter(gl.CURRENT_PROGRAM) as WebGLProgram;
        const index = [...document.querySelectorAll('figure[data-widget]')].indexOf(node);
        ((window as BenchWindow).benchPrograms ??= new Map()).set(index, program); // the bare frame draws with this very program
        const uniforms: UniformSnapshot[] = [];
        const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
        for (let i = 0; i < count; i++) {
            const info = gl.getActiveUniform(program, i)!;
            const value = gl.getUniform(program, gl.getUniformLocation(program, info.name)!);
            uniforms.push({ name: info.name, type: info.type, value: typeof value === 'number' || typeof value === 'boolean' ? [Number(value)] : Array.from(value as ArrayLike<number>) });
        }
        const [width, height] = [gl.drawingBufferWidth, gl.drawingBufferHeight];
        let exhaustedShare: number | null = null;
        try {
            // At the canvas's full size, as a still is drawn.
            const raw = widget.renderPixels(Math.round(canvas.clientWidth * devicePixelRatio), Math.round(canvas.clientHeight * devicePixelRatio), { float: true, defines: { RAW_OUTPUT: true } }).data;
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
        return { name: (node as HTMLElement).dataset.widget ?? '', index, width, height, fragment: widget.source?.source ?? '', uniforms, exhaustedShare };
    });
}

export const frame = (page: Page, which: FrameKind): Promise<FrameSample> => page.evaluate(timedFrame, which);

/** What installBare needs to replay a prepared widget's last frame (linked: one more, for a linked figure). */
export function bareRequest(prepared: Prepared, linked: boolean): BareRequest {
    return { vertex: composeShader(fullscreenVertex).source, fragment: prepared.fragment, uniforms: prepared.uniforms, width: prepared.width, height: prepared.height, linked, figure: prepared.index };
}
const frameMs = (s: FrameSample) => s.frameMs;
const painted = (s: FrameSample) => s.paintedMs;
const medianMs = (samples: FrameSample[]) => median(samples.map(frameMs));
const medianPaintedMs = (samples: FrameSample[]) => median(samples.map(painted));
const drawnInHalf = (samples: FrameSample[]) => [...new Set(samples.flatMap((s) => s.othersDrawn))].filter((name) => 2 * samples.filter((s) => s.othersDrawn.includes(name)).length >= samples.length);

/**
 * The input frames with the work their handler left to later tasks counted in, when it ran before the frame: the time
 * to the bench's timer beyond that timer's own latency (the forced frames', which queue nothing). queuedMs is then that
 * work's ms, 0 when the frame began before the timer ran (such frames are counted in the row's queuedUnseen).
 */
function withQueuedWork(input: FrameSample[], forced: FrameSample[]): FrameSample[] {
    const timerMs = median(forced.flatMap((s) => (s.queuedMs === null ? [] : [s.queuedMs]))) ?? 0;
    return input.map((s) => {
        const held = s.queuedMs === null ? 0 : Math.max(0, s.queuedMs - timerMs);
        return { ...s, frameMs: s.frameMs + held, paintedMs: s.paintedMs + held, beforeDrawMs: s.beforeDrawMs + held, queuedMs: s.queuedMs === null ? null : held };
    });
}

type Samples = Record<FrameKind, FrameSample[]>;
const noSamples = (): Samples => ({ input: [], forced: [], bare: [], 'bare-again': [], 'bare-linked': [], 'after-input': [], 'after-forced': [], 'knob-alone': [] });
/** Every run's frames of each kind together. */
function merged(runs: Samples[]): Samples {
    const all = noSamples();
    for (const run of runs) for (const kind of Object.keys(all) as FrameKind[]) all[kind].push(...run[kind]);
    return all;
}

/**
 * Two kinds' frames timed in the same round, moments apart, as a ratio taken round by round: what drifts between
 * rounds (the load, the other processes) cancels in each ratio, which two medians of their own do not do. Its median
 * over every round of every run, the lowest and highest of the runs' own medians, and the median's interval.
 */
function pairedSpread(runs: Samples[], a: FrameKind, b: FrameKind, ms = frameMs): Spread {
    const perRun = runs.map((run) => run[a].map((s, i) => ms(s) / ms(run[b][i])));
    const runMedians = perRun.map(median);
    return { median: median(perRun.flat()), low: Math.min(...runMedians), high: Math.max(...runMedians), interval: medianInterval(perRun) };
}

/** Whether a ratio's interval holds the target: the runs so far cannot tell whether the widget is within it. */
const undecided = (ratio: Spread) => ratio.interval.low <= TARGET_RATIO && ratio.interval.high > TARGET_RATIO;

/** `count` runs of ROUNDS_PER_RUN rounds of every frame kind, each round in an order of its own drawn from `random`; with linked figures, their bare frame too. */
async function interleavedRuns(page: Page, linked: boolean, count: number, random: () => number): Promise<Samples[]> {
    const kinds: FrameKind[] = linked ? [...KINDS, 'bare-linked'] : KINDS;
    for (const kind of [...kinds, ...kinds]) await frame(page, kind); // warm-up
    const runs: Samples[] = [];
    for (let run = 0; run < count; run++) {
        const samples = noSamples();
        for (let round = 0; round < ROUNDS_PER_RUN; round++) {
            for (const kind of inOrderOfRound(kinds, random)) samples[kind].push(await frame(page, kind));
        }
        samples.input = withQueuedWork(samples.input, samples.forced);
        runs.push(samples);
    }
    return runs;
}

/** The figures an input on this widget also redraws (its linked figures), from a few input frames. */
async function linkedFigures(page: Page): Promise<string[]> {
    const samples: FrameSample[] = [];
    for (let i = 0; i < LINK_PROBES; i++) samples.push(await frame(page, 'input'));
    return drawnInHalf(samples);
}

/** The overlay's share, if the widget has one: input frames and the frames after, for each way of drawing it, interleaved. */
async function overlayShare(page: Page): Promise<OverlayShare | null> {
    if (!(await page.evaluate(setOverlayMode, 'as-drawn' as OverlayMode))) return null;
    const samples = Object.fromEntries(OVERLAY_MODES.map((mode) => [mode, { input: [] as FrameSample[], after: [] as FrameSample[] }]));
    const random = seededRandom(ORDER_SEED);
    for (let i = 0; i < RUNS * ROUNDS_PER_RUN; i++) {
        for (const mode of inOrderOfRound(OVERLAY_MODES, random)) {
            await page.evaluate(setOverlayMode, mode);
            samples[mode].input.push(await frame(page, 'input'));
            samples[mode].after.push(await frame(page, 'after-input'));
        }
    }
    await page.evaluate(setOverlayMode, 'as-drawn' as OverlayMode);
    return Object.fromEntries(OVERLAY_MODES.map((mode) => [mode, { inputMs: medianMs(samples[mode].input), afterMs: medianMs(samples[mode].after) }])) as OverlayShare;
}

export async function measureWidgets(browser: Browser, siteUrl: string, pages: string[], log: (line: string) => void): Promise<WidgetRow[]> {
    const rows: WidgetRow[] = [];
    for (const path of pages) {
        const { page, problems } = await openPage(browser, siteUrl + path);
        // An animating widget (the landing hero) would draw its own frames between the timed ones; hold it still.
        await page.emulateMedia({ reducedMotion: 'reduce' });
        const figures = page.locator('figure[data-widget]');
        for (let i = 0; i < (await figures.count()); i++) {
            const figure = figures.nth(i);
            if (!(await bringOnScreen(page, figure))) continue;
            const loggedBefore = problems.console.length;
            const knob = await figure.evaluate(installKnob as (node: Element) => string);
            const companions = await figure.evaluate(installCompanions as (node: Element) => string[]);
            const governedScale = await page.evaluate(pinGovernor, SETTLE_FRAMES);
            const widget = await prepareWidget(figure);
            const compileMs = await page.evaluate(installBare, bareRequest(widget, false));
            const linked = await linkedFigures(page);
            for (const name of linked) await page.evaluate(installBare, bareRequest(await prepareWidget(page.locator(`figure[data-widget="${name}"]`)), true));
            const bareKind: FrameKind = linked.length > 0 ? 'bare-linked' : 'bare';
            const random = seededRandom(ORDER_SEED);
            const runs = await interleavedRuns(page, linked.length > 0, RUNS, random);
            let ratio = pairedSpread(runs, 'input', bareKind);
            if (undecided(ratio)) {
                runs.push(...(await interleavedRuns(page, linked.length > 0, MORE_RUNS, random)));
                ratio = pairedSpread(runs, 'input', bareKind);
            }
            const all = merged(runs);
            const bare = all[bareKind];
            const suspects = await page.evaluate(timeSuspects, SUSPECT_MOVES);
            const overlay = await overlayShare(page);
            const widgetFrames = [...all.input, ...all.forced];
            const bytesPerFrame = Math.max(0, (await allocatedBytes(page, () => frame(page, 'input'), SUSPECT_MOVES)) - (await allocatedBytes(page, () => frame(page, 'bare'), SUSPECT_MOVES)));
            const row: WidgetRow = {
                page: path, widget: widget.name, width: widget.width, height: widget.height, governedScale, knob,
                inputMs: medianMs(all.input), forcedMs: medianMs(all.forced), bareMs: medianMs(all.bare),
                linkedBareMs: linked.length > 0 ? medianMs(all['bare-linked']) : null, afterInputMs: medianMs(all['after-input']), afterForcedMs: medianMs(all['after-forced']),
                inputPaintedMs: medianPaintedMs(all.input), barePaintedMs: medianPaintedMs(bare),
                runs: runs.length, ratio, paintedRatio: pairedSpread(runs, 'input', bareKind, painted),
                forcedRatio: pairedSpread(runs, 'forced', 'bare'), selfRatio: pairedSpread(runs, 'bare-again', 'bare'),
                fastRatio: fastRatio(all.input, bare), fastSelfRatio: fastRatio(all['bare-again'], all.bare),
                knobRatio: pairedSpread(runs, 'knob-alone', bareKind), ownRatio: pairedSpread(runs, 'input', 'knob-alone'),
                fastOwnRatio: fastRatio(all.input, all['knob-alone']),
                handlerMs: median(all.input.map((s) => s.handlerMs)), beforeDrawMs: median(all.input.map((s) => s.beforeDrawMs)),
                queuedMs: median(all.input.map((s) => s.queuedMs ?? 0)), queuedUnseen: all.input.filter((s) => s.queuedMs === null).length,
                readoutLayoutMs: median(suspects.readoutLayoutMs), cleanReadMs: median(suspects.cleanReadMs), lookupMs: median(suspects.lookupMs),
                bytesPerFrame, lost: widgetFrames.filter((s) => s.lost).length,
                undrawn: widgetFrames.filter((s) => !s.lost && !s.drew).length, resized: widgetFrames.filter((s) => !s.lost && !s.sameSize).length,
                logged: problems.console.slice(loggedBefore), alsoDrawn: drawnInHalf(all.input), companions, overlay,
                compileMs, sourceLines: widget.fragment.split('\n').length - 1, exhaustedShare: widget.exhaustedShare,
            };
            rows.push(row);
            log(`  ${path} ${row.widget}: input ${row.inputMs.toFixed(2)} ms, forced ${row.forcedMs.toFixed(2)} ms, bare ${row.bareMs.toFixed(2)} ms${companions.length > 0 ? ` (with ${companions.join(', ')})` : ''}${row.linkedBareMs === null ? '' : `, with ${linked.join(', ')} ${row.linkedBareMs.toFixed(2)} ms`}: ${row.ratio.median.toFixed(3)}× [${row.ratio.interval.low.toFixed(3)}–${row.ratio.interval.high.toFixed(3)}] (${row.ratio.low.toFixed(2)}–${row.ratio.high.toFixed(2)}, ${row.runs} runs), through paint ${row.paintedRatio.median.toFixed(2)}×, forced ${row.forcedRatio.median.toFixed(2)}×, bare against itself ${row.selfRatio.median.toFixed(2)}×, fast frames ${row.fastRatio.toFixed(2)}× (bare ${row.fastSelfRatio.toFixed(2)}×), the knob alone ${row.knobRatio.median.toFixed(2)}×, the widget's own ${row.ownRatio.median.toFixed(2)}× (fast ${row.fastOwnRatio.toFixed(2)}×)`
                + `${row.lost + row.undrawn + row.resized > 0 ? `; frames in a lost context ${row.lost}, undrawn ${row.undrawn}, at another size ${row.resized}` : ''}${row.logged.length > 0 ? `; the page logged: ${row.logged.join(' | ')}` : ''}`);
        }
        await page.close();
    }
    return rows;
}
