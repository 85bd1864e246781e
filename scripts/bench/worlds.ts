// Level 5's benchmark rows (bench/WORLDS.md): on headless llvmpipe at 850 × 426, the reflections'
// evaluations and milliseconds per bounce with the big sphere marched and traced, and the two
// fractals' evaluations and milliseconds per frame with and without their bounding volume, with
// their misses against a reference march of tiny steps (lib/scenes/fractal-reference.ts).
import type { Page } from 'playwright-core';
import { MARCH_STATUS_BY_CODE } from '../../lib/march.ts';
import { type FractalView, type Orbit } from '../../lib/scenes/fractals.ts';
import { type MissReport, pixelRays, referenceMarches, scoreAgainstReference } from '../../lib/scenes/fractal-reference.ts';
import { REFLECTIONS_SCHEMA } from '../../lib/scenes/reflections.ts';

export const [WORLDS_WIDTH, WORLDS_HEIGHT] = [850, 426];
/** The reference march is long in float64: misses are scored on a picture a fifth as wide and tall. */
export const [MISS_WIDTH, MISS_HEIGHT] = [170, 85];
// The fastest of several frames: the machine is shared, and other work only ever slows a frame down.
const FRAMES = 7;

export type BounceRow = { bounces: number; traced: boolean; evaluations: number[]; ms: number };
export type FractalRow = { name: string; state: Record<string, unknown>; evaluations: number; outOfSteps: number; ms: number; misses: MissReport };

type Measured = { evaluations: number[]; outOfSteps: number; ms: number };

/** In the page: the widget's frame time (the fastest of FRAMES forced renders with readback) and its GPU counts. */
function measure(page: Page, widget: string, state: Record<string, unknown>, countDefines: Record<string, boolean>, countChannels: number[]): Promise<Measured> {
    return page.evaluate(({ widget, state, countDefines, countChannels, width, height, frames }) => {
        const w = window.signedDistance.widgets.get(document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!)!;
        w.set(state);
        const times: number[] = [];
        w.renderPixels(width, height); // compiles the program first
        for (let i = 0; i < frames; i++) {
            const start = performance.now();
            w.renderPixels(width, height);
            times.push(performance.now() - start);
        }
        const raw = w.renderPixels(width, height, { float: true, defines: countDefines }).data;
        const sums = [0, 0, 0, 0];
        let outOfSteps = 0;
        for (let i = 0; i < raw.length; i += 4) {
            for (let c = 0; c < 4; c++) sums[c] += raw[i + c];
            if (raw[i + 2] === 3) outOfSteps++;
        }
        const pixels = width * height;
        return { evaluations: countChannels.map((c) => sums[c] / pixels), outOfSteps: outOfSteps / pixels, ms: Math.min(...times) };
    }, { widget, state, countDefines, countChannels, width: WORLDS_WIDTH, height: WORLDS_HEIGHT, frames: FRAMES });
}

export async function measureReflections(page: Page, log: (line: string) => void): Promise<BounceRow[]> {
    const rows: BounceRow[] = [];
    for (const traced of [false, true]) {
        for (let bounces = 0; bounces <= 3; bounces++) {
            const m = await measure(page, 'reflections', { bounces, offset: REFLECTIONS_SCHEMA.offset.default, traced }, { COST_OUTPUT: true, SPHERE_TRACED: traced }, [0, 1, 2, 3]);
            rows.push({ bounces, traced, evaluations: m.evaluations.slice(0, bounces + 1), ms: m.ms });
            log(`reflections, ${bounces} bounce(s), sphere ${traced ? 'traced' : 'marched'}: ${m.ms.toFixed(0)} ms`);
        }
    }
    return rows;
}

const FRACTAL_CASES: [string, Record<string, unknown>][] = [
    ['Mandelbulb, power 8, 8 iterations, f / 1.25, bounding sphere', { fractal: 'mandelbulb', bounding: true }],
    ['the same without the bounding sphere', { fractal: 'mandelbulb', bounding: false }],
    ['the same with the bounding sphere, f / 1', { fractal: 'mandelbulb', bounding: true, lipschitz: 1 }],
    ['Mandelbulb, power 8, 15 iterations, bounding sphere', { fractal: 'mandelbulb', bounding: true, bulbIterations: 15 }],
    ['Menger sponge, 4 folds, bounding cube', { fractal: 'menger', bounding: true }],
    ['the same without the bounding cube', { fractal: 'menger', bounding: false }],
    ['Menger sponge, 6 folds, bounding cube', { fractal: 'menger', bounding: true, spongeIterations: 6 }],
];

type FractalState = { fractal: 'mandelbulb' | 'menger'; power: number; bulbIterations: number; spongeIterations: number; lipschitz: number; bounding: boolean; yaw: number; pitch: number; distance: number };

export async function measureFractals(page: Page, log: (line: string) => void): Promise<FractalRow[]> {
    const defaults = await page.evaluate(() => ({ ...window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="fractals"]')!)!.state }));
    const rows: FractalRow[] = [];
    for (const [name, patch] of FRACTAL_CASES) {
        const state = { ...defaults, ...patch } as unknown as FractalState;
        const m = await measure(page, 'fractals', state, { RAW_OUTPUT: true }, [1]);
        const menger = state.fractal === 'menger';
        const view: FractalView = { fractal: state.fractal, power: state.power, iterations: menger ? state.spongeIterations : state.bulbIterations, bounding: state.bounding, lipschitz: state.lipschitz };
        const orbit: Orbit = { yaw: state.yaw, pitch: state.pitch, distance: state.distance };
        const reference = referenceMarches(view, orbit, pixelRays(orbit, MISS_WIDTH, MISS_HEIGHT));
        const raw = await page.evaluate(({ width, height }) => {
            const w = window.signedDistance.widgets.get(document.querySelector<HTMLElement>('figure[data-widget="fractals"]')!)!;
            return Array.from(w.renderPixels(width, height, { float: true, defines: { RAW_OUTPUT: true } }).data);
        }, { width: MISS_WIDTH, height: MISS_HEIGHT });
        const gpu = reference.map((_, i) => ({ t: raw[i * 4], status: MARCH_STATUS_BY_CODE[raw[i * 4 + 2]] }));
        rows.push({ name, state: patch, evaluations: m.evaluations[0], outOfSteps: m.outOfSteps, ms: m.ms, misses: scoreAgainstReference(gpu, reference) });
        log(`${name}: ${m.ms.toFixed(0)} ms`);
    }
    return rows;
}

export function writeWorldsReport(results: { date: string; renderer: string; load: number; reflections: BounceRow[]; fractals: FractalRow[] }): string {
    const f1 = (x: number) => x.toFixed(1);
    const lines = [
        '# Level 5 on llvmpipe: reflections and fractals',
        '',
        `Measured ${results.date} on ${results.renderer}, ${WORLDS_WIDTH} × ${WORLDS_HEIGHT} pixels, the fastest of ${FRAMES} frames`,
        '(each a forced render with readback). Written by `node scripts/bench-worlds.mjs`; the numbers the page quotes come from here.',
        `The machine's load average was ${results.load.toFixed(1)} at the end of the run: milliseconds are only as steady as that allows, while`,
        'evaluations are counted, not timed, and do not depend on it.',
        '',
        '## Reflections: evaluations and milliseconds per bounce',
        '',
        'Evaluations of the field per pixel, counted on the GPU (march steps, and four for each marched normal); "ms" is the',
        'whole frame and "+ms" what the last bounce added.',
        '',
        '| sphere | bounces | primary | bounce 1 | bounce 2 | bounce 3 | total | ms | +ms |',
        '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
    ];
    results.reflections.forEach((row, i) => {
        const previous = row.bounces > 0 ? results.reflections[i - 1].ms : null;
        const cells = [0, 1, 2, 3].map((b) => (b < row.evaluations.length ? f1(row.evaluations[b]) : ''));
        const total = row.evaluations.reduce((a, b) => a + b, 0);
        lines.push(`| ${row.traced ? 'traced' : 'marched'} | ${row.bounces} | ${cells.join(' | ')} | ${f1(total)} | ${row.ms.toFixed(0)} | ${previous === null ? '' : (row.ms - previous).toFixed(0)} |`);
    });
    lines.push(
        '',
        '## Fractals: misses, evaluations and milliseconds per frame',
        '',
        `Misses are scored at ${MISS_WIDTH} × ${MISS_HEIGHT} against a float64 reference march of the same field at f / 20 with a`,
        'surface band of 1e-4·t: "missed" passed the far limit where the reference hits, "tunnelled" hit a surface more than',
        '0.02 beyond the reference\'s, "out of steps" gave up there.',
        '',
        '| case | evaluations per pixel | out of steps | ms per frame | reference hits | missed | tunnelled | out of steps there |',
        '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
        ...results.fractals.map((r) => `| ${r.name} | ${f1(r.evaluations)} | ${(100 * r.outOfSteps).toFixed(2)} % | ${r.ms.toFixed(0)} | ${r.misses.referenceHits} | ${r.misses.misses} | ${r.misses.tunnelled} | ${r.misses.outOfSteps} |`),
        '',
    );
    return lines.join('\n');
}
