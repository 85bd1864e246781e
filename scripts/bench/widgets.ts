// The benchmark's widget pass: every figure[data-widget] of the built pages, its frame after a real
// input on a knob as the reader gets it, against a bare frame that draws the programs the input
// draws with and nothing else (./bare-frame.ts, ./in-page.ts), the two interleaved over repeated runs; a governed
// widget held at the scale its governor settles at while the knob moves (./pin-governor.ts).
import type { Browser, Page } from 'playwright-core';
import { openPage } from '../../tests/helpers/browser.ts';
import { seededRandom } from '../../tests/helpers/random.ts';
import { installSecondPictures, prepareFigure } from './bare-frame.ts';
import { type FrameKind, type FrameSample, type Prepared, exhaustedShare, installKnob, timedFrame } from './in-page.ts';
import { pinGovernor } from './pin-governor.ts';
import { type Interval, median, medianInterval } from './stats.ts';

/** Runs of ROUNDS_PER_RUN rounds; each round times one input frame and one bare frame, in an order of its own. */
export const RUNS = 16;
export const ROUNDS_PER_RUN = 6;
/** A widget frame this much cheaper than the bare frame means the baseline is broken, not the widget fast. */
export const BROKEN_BASELINE_RATIO = 0.9;
/** Knob moves in a row, one an animation frame, over which a governed widget's scale settles before it is held. */
export const SETTLE_FRAMES = 30;
/** Input frames timed to find the linked figures an input also redraws, before their bare programs are noted. */
const LINK_PROBES = 4;
const ORDER_SEED = 13;
const KINDS: FrameKind[] = ['input', 'bare'];

/** The median of round-by-round ratios over every run, and its interval from resampling whole runs (./stats.ts). */
export type Ratio = { median: number; interval: Interval };

export type WidgetRow = {
    /** The drawing buffer every frame was timed at, and for a governed widget the scale its governor settled at and was held at. */
    page: string; widget: string; width: number; height: number; governedScale: number | null; knob: string;
    /** Median ms of the input frames (the work the handler queued included) and of the bare frames, and their ratio round by round. */
    inputMs: number; bareMs: number; ratio: Ratio; runs: number;
    /** Median main-thread ms per input: the handler, the work it queued, the frame callbacks before the readback. */
    jsMs: number;
    /** Input frames that began before the work their handler queued could be timed. */
    queuedUnseen: number;
    /** Input frames whose context was lost by the frame's end; of the others, those with no draw call of the widget, or drawn at another buffer size than the bare frame's. */
    lost: number; undrawn: number; resized: number;
    /** The errors and warnings the page logged while this widget was measured. */
    logged: string[];
    /** Linked figures (they drew in at least half the input frames), replayed in the bare frame; second pictures repainted in it. */
    linked: string[]; secondPictures: string[];
    /** Share of out-of-steps rays in the RAW_OUTPUT readback, or null when the widget has none. */
    exhaustedShare: number | null;
};

/** The bare frame's ratio is broken below BROKEN_BASELINE_RATIO, or when the widget drew another buffer or lost its context. */
export const brokenBaseline = (w: WidgetRow) => w.ratio.median < BROKEN_BASELINE_RATIO || w.resized > 0 || w.lost > 0;

const frame = (page: Page, which: FrameKind): Promise<FrameSample> => page.evaluate(timedFrame, which);
/** Passed to the page whole: an evaluated function must be self-contained. */
const prepare = prepareFigure as (node: Element, linked: boolean) => Promise<Prepared>;
const drawnInHalf = (samples: FrameSample[]) => [...new Set(samples.flatMap((s) => s.othersDrawn))].filter((name) => 2 * samples.filter((s) => s.othersDrawn.includes(name)).length >= samples.length);

/**
 * The kinds in a new order for each round, shuffled (seeded: the same orders in every bench run): a frame leaves
 * after-effects on the next ones, past the idle frames between them, so neither kind always comes after the other.
 */
function inOrderOfRound<T>(items: readonly T[], random: () => number): T[] {
    const order = [...items];
    for (let i = order.length - 1; i > 0; i--) {
        const j = Math.floor(random() * (i + 1));
        [order[i], order[j]] = [order[j], order[i]];
    }
    return order;
}

type Round = { input: FrameSample; bare: FrameSample };

/**
 * RUNS runs of ROUNDS_PER_RUN rounds. An input frame counts the work its handler left to later tasks when that ran
 * before the frame: the time to the bench's timer beyond the timer's own latency in the bare frames, which queue nothing.
 */
async function interleavedRuns(page: Page): Promise<Round[][]> {
    for (const kind of [...KINDS, ...KINDS]) await frame(page, kind); // warm-up
    const random = seededRandom(ORDER_SEED);
    const runs: Round[][] = [];
    for (let run = 0; run < RUNS; run++) {
        const rounds: Round[] = [];
        for (let round = 0; round < ROUNDS_PER_RUN; round++) {
            const timed: Partial<Round> = {};
            for (const kind of inOrderOfRound(KINDS, random)) timed[kind] = await frame(page, kind);
            rounds.push(timed as Round);
        }
        runs.push(rounds);
    }
    const timerMs = median(runs.flat().flatMap(({ bare }) => (bare.queuedMs === null ? [] : [bare.queuedMs]))) ?? 0;
    return runs.map((rounds) => rounds.map(({ input, bare }) => {
        const held = input.queuedMs === null ? 0 : Math.max(0, input.queuedMs - timerMs);
        return { bare, input: { ...input, frameMs: input.frameMs + held, queuedMs: input.queuedMs === null ? null : held } };
    }));
}

/** Measures the figure at `index` of an open page, or returns null for a figure that is no widget. */
async function measureFigure(page: Page, path: string, index: number, logged: () => string[]): Promise<WidgetRow | null> {
    const figure = page.locator('figure[data-widget]').nth(index);
    // Off-screen widgets may have handed their context back to the page's budget: bring this one on screen.
    await figure.scrollIntoViewIfNeeded();
    await page.waitForFunction((node) => node?.getAttribute('data-state') === 'ready', await figure.elementHandle(), { timeout: 20_000 });
    if (!(await figure.evaluate((node) => window.signedDistance.widgets.has(node as HTMLElement) && node.querySelector('canvas') !== null))) return null;
    const knob = await figure.evaluate(installKnob as (node: Element) => string);
    const secondPictures = await figure.evaluate(installSecondPictures as (node: Element) => string[]);
    const governedScale = await page.evaluate(pinGovernor, SETTLE_FRAMES);
    const widget = await figure.evaluate(prepare, false);
    const exhausted = await figure.evaluate(exhaustedShare as (node: Element) => number | null);
    const probes: FrameSample[] = [];
    for (let i = 0; i < LINK_PROBES; i++) probes.push(await frame(page, 'input'));
    const linked = drawnInHalf(probes);
    for (const name of linked) await page.locator(`figure[data-widget="${name}"]`).evaluate(prepare, true);
    const runs = await interleavedRuns(page);
    const rounds = runs.flat();
    const input = rounds.map((r) => r.input);
    const ratios = runs.map((run) => run.map((r) => r.input.frameMs / r.bare.frameMs));
    const drawn = input.filter((s) => !s.lost);
    return {
        page: path, widget: widget.name, width: widget.width, height: widget.height, governedScale, knob,
        inputMs: median(input.map((s) => s.frameMs)), bareMs: median(rounds.map((r) => r.bare.frameMs)),
        ratio: { median: median(ratios.flat()), interval: medianInterval(ratios) }, runs: runs.length,
        jsMs: median(input.map((s) => s.handlerMs + (s.queuedMs ?? 0) + s.callbacksMs)), queuedUnseen: input.filter((s) => s.queuedMs === null).length,
        lost: input.length - drawn.length, undrawn: drawn.filter((s) => !s.drew).length, resized: drawn.filter((s) => !s.sameSize).length,
        logged: logged(), linked, secondPictures, exhaustedShare: exhausted,
    };
}

export async function measureWidgets(browser: Browser, siteUrl: string, pages: string[], log: (line: string) => void): Promise<WidgetRow[]> {
    const rows: WidgetRow[] = [];
    for (const path of pages) {
        const { page, problems } = await openPage(browser, siteUrl + path);
        // An animating widget (the landing hero) would draw its own frames between the timed ones; hold it still.
        await page.emulateMedia({ reducedMotion: 'reduce' });
        for (let i = 0; i < (await page.locator('figure[data-widget]').count()); i++) {
            const before = problems.console.length;
            const row = await measureFigure(page, path, i, () => problems.console.slice(before));
            if (row === null) continue;
            rows.push(row);
            const { ratio } = row;
            log(`  ${path} ${row.widget}: input ${row.inputMs.toFixed(2)} ms, bare ${row.bareMs.toFixed(2)} ms${[...row.linked, ...row.secondPictures].length > 0 ? ` (with ${[...row.linked, ...row.secondPictures].join(', ')})` : ''}: `
                + `${ratio.median.toFixed(3)}× [${ratio.interval.low.toFixed(3)}–${ratio.interval.high.toFixed(3)}], JS ${row.jsMs.toFixed(2)} ms`
                + `${row.lost + row.undrawn + row.resized > 0 ? `; frames in a lost context ${row.lost}, undrawn ${row.undrawn}, at another size ${row.resized}` : ''}${row.logged.length > 0 ? `; the page logged: ${row.logged.join(' | ')}` : ''}`);
        }
        await page.close();
    }
    return rows;
}
