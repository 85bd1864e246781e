// Writes bench/REPORT.md from the measured rows: how long each pass took, targets first, then the
// speed-ups, the figure, the float32 extremes, the widgets, the hit depth, links to the companion
// files, and every row.
import type { Row } from './march-rows.ts';
import type { FarRow, InsideRow } from './targets.ts';
import { type HitDepthRow, hitDepthSection } from './hit-depth.ts';
import { widgetSection } from './widget-report.ts';
import type { WidgetRow } from './widgets.ts';
import { type CompanionRun, companionSection } from './companions.ts';
import { type GovernorRow, governorTarget } from './governor.ts';
import { fixed, pct, table } from './markdown.ts';

/** A part of the run and its seconds, in the order they ran. */
export type Pass = { name: string; seconds: number };

export type BenchResults = {
    date: string; renderer: string; width: number; height: number; frames: number;
    /** Seconds from node scripts/bench.mjs's start to the report, and each pass's. */
    seconds: number; passes: Pass[];
    /** The machine's one-minute load average when the run started and when it ended, and its cores. */
    load: { start: number; end: number; cores: number };
    rows: Row[]; far: FarRow[]; inside: InsideRow[]; widgets: WidgetRow[]; governor: GovernorRow; hitDepth: HitDepthRow[]; companions: CompanionRun[]; headlineSteps: number;
};

const PLAIN = 'sphere tracing (ω = 1)';
const KEINERT = 'over-relaxed ω = 1.2';
const AUTO = 'auto-relaxed';
const SCENE = 'sphere + ground plane';

/** Fewer evaluations of `marcher` than plain sphere tracing, per epsilon, at MAX_STEPS = steps. */
function savings(rows: Row[], marcher: string, steps: number) {
    return [...new Set(rows.map((r) => r.epsilonLabel))].map((label) => {
        const pick = (name: string) => rows.find((r) => r.scene === SCENE && r.maxSteps === steps && r.epsilonLabel === label && r.marcher === name)!;
        const plain = pick(PLAIN);
        const other = pick(marcher);
        return { label, plain, other, saving: 1 - other.meanEvaluations / plain.meanEvaluations };
    });
}

/** False misses a marcher adds over plain sphere tracing in the same row, summed over every row. */
function extraMisses(rows: Row[], marcher: string): number {
    return rows.filter((r) => r.marcher === marcher).reduce((sum, r) => {
        const plain = rows.find((p) => p.marcher === PLAIN && p.scene === r.scene && p.epsilon === r.epsilon && p.maxSteps === r.maxSteps)!;
        return sum + Math.max(0, r.falseMisses - plain.falseMisses);
    }, 0);
}

type Saving = ReturnType<typeof savings>[number];

/** Says whether GPU time followed the evaluations at the headline row, and why it may not. */
function timeNote(auto: Saving, keinert: Saving): string {
    const ratio = (s: Saving) => s.other.gpuMs / s.plain.gpuMs;
    const times = `At ε = half a pixel the GPU took ${fixed(auto.plain.gpuMs)} ms per frame with ω = 1, ${fixed(keinert.other.gpuMs)} ms over-relaxed (ω = 1.2) and ${fixed(auto.other.gpuMs)} ms auto-relaxed.`;
    if (ratio(auto) < 1 && ratio(keinert) < 1) return `${times} Time followed the evaluations here.`;
    return `${times} **On this renderer the time does not follow the evaluations.** The likely cause: the reference
fields cost a handful of instructions each, so the relaxed loops' own work per iteration (the overlap test, the slope average
and its division, the extra branch) weighs as much as the evaluations they save; and llvmpipe shades pixels in SIMD
groups that run until their slowest ray, where a back-step costs the whole group. Fewer evaluations pay where
map() is expensive; quote the savings as evaluations, not as frame time.`;
}

export function writeReport(results: BenchResults): string {
    const { rows, far, inside, widgets, hitDepth, headlineSteps } = results;
    const headline = (marcher: string) => savings(rows, marcher, headlineSteps).find((s) => s.label.startsWith('half pixel'))!;
    const auto = headline(AUTO);
    const keinert = headline(KEINERT);
    const autoRange = savings(rows, AUTO, headlineSteps).map((s) => s.saving);
    const keinertRange = savings(rows, KEINERT, headlineSteps).map((s) => s.saving);
    const autoExtra = extraMisses(rows, AUTO);
    const keinertExtra = extraMisses(rows, KEINERT);
    const farMisses = far.reduce((sum, r) => sum + r.falseMisses, 0);
    const insideWorst = Math.max(...inside.map((r) => r.maxEvaluations));
    const firstLight = widgets.find((w) => w.widget === 'first-light');
    const verdict = (met: boolean) => (met ? 'met' : '**missed**');

    const targets: string[][] = [
        ['automatic relaxation ≥ 25 % fewer mean evaluations on sphere + ground plane, 0 extra misses',
            `${pct(auto.saving)} at ε = half a pixel (${pct(Math.min(...autoRange))} to ${pct(Math.max(...autoRange))} over the five ε); ${autoExtra} extra false misses over all ${rows.length / 4} rows`,
            verdict(auto.saving >= 0.25 && autoExtra === 0)],
        ['Keinert over-relaxation with the fall-back ≥ 10 % fewer', `ω = 1.2: ${pct(keinert.saving)} at ε = half a pixel (${pct(Math.min(...keinertRange))} to ${pct(Math.max(...keinertRange))}); ${keinertExtra} extra false misses`,
            verdict(keinert.saving >= 0.1 && keinertExtra === 0)],
        ['0 false misses at distance 1e4 and 1e5 on the GPU in float32', `${farMisses} false misses over ${far.reduce((s, r) => s + r.raysWithRoot, 0)} rays with a root (every marcher)`, verdict(farMisses === 0)],
        ['a camera inside resolved in ≤ 8 evaluations', `${insideWorst} evaluation${insideWorst === 1 ? '' : 's'} (hit at t = 0 on every ray: ${inside.every((r) => r.allHitAtZero)})`, verdict(insideWorst <= 8 && inside.every((r) => r.allHitAtZero))],
        ['exhausted rays ≤ 0.1 % of first light\'s pixels at default knobs',
            firstLight?.exhaustedShare != null ? pct(firstLight.exhaustedShare) : 'not measured: no first-light widget with a (t, steps, status) RAW_OUTPUT in this build',
            firstLight?.exhaustedShare != null ? verdict(firstLight.exhaustedShare <= 0.001) : '**missed** (not measurable here)'],
        governorTarget(results.governor),
    ];

    const speedups = (steps: number) => table(
        ['ε', 'ω = 1 evaluations', 'ω = 1.2', 'ω = 1.6', 'auto-relaxed', 'false misses (ω = 1 / 1.2 / 1.6 / auto)', 'GPU ms (ω = 1 / 1.2 / 1.6 / auto)'],
        [...new Set(rows.map((r) => r.epsilonLabel))].map((label) => {
            const pick = (name: string) => rows.find((r) => r.scene === SCENE && r.maxSteps === steps && r.epsilonLabel === label && r.marcher === name)!;
            const plain = pick(PLAIN);
            const cell = (name: string) => `${fixed(pick(name).meanEvaluations)} (${pct(1 - pick(name).meanEvaluations / plain.meanEvaluations)} fewer)`;
            return [label, fixed(plain.meanEvaluations), cell(KEINERT), cell('over-relaxed ω = 1.6'), cell(AUTO),
                [PLAIN, KEINERT, 'over-relaxed ω = 1.6', AUTO].map((n) => pick(n).falseMisses).join(' / '),
                [PLAIN, KEINERT, 'over-relaxed ω = 1.6', AUTO].map((n) => fixed(pick(n).gpuMs)).join(' / ')];
        }),
    );

    const allRows = [...new Set(rows.map((r) => r.scene))].map((scene) => `### ${scene}\n\n${table(
        ['ε', 'MAX_STEPS', 'marcher', 'mean eval.', 'p95 eval.', 'false misses', 'false hits', 'depth mean', 'depth p99', 'depth max', 'exhausted', 'GPU ms'],
        rows.filter((r) => r.scene === scene).map((r) => [r.epsilonLabel, r.maxSteps, r.marcher, fixed(r.meanEvaluations), r.p95Evaluations, r.falseMisses, r.falseHits,
            fixed(r.depthMean, 3), fixed(r.depthP99, 2), fixed(r.depthMax, 1), pct(r.exhaustedShare), fixed(r.gpuMs)]),
    )}`).join('\n\n');

    return `# Benchmark: error against run time

Written by \`npm run bench\` (\`scripts/bench.mjs\`); do not edit by hand. Run ${results.date}, ${Math.round(results.seconds)} s in all
(${results.passes.map((p) => `${p.name} ${Math.round(p.seconds)} s`).join(', ')}), on headless Chromium with **${results.renderer}**,
under a one-minute load average of ${results.load.start.toFixed(1)} at the start and ${results.load.end.toFixed(1)} at the end on ${results.load.cores} cores
(a load above the cores stretches and spreads every time below).

How it measures:
- Each reference scene is marched on the GPU for every ray of a ${results.width} × ${results.height} camera
  (\`tests/pages/march-rays.html\`, \`shaders/tests/march-rays.frag\`), which writes t, steps and status into an
  RGBA32F target read back with \`readPixels(FLOAT)\`. The rays are rounded to float32 in Node, and their
  analytic first roots (\`lib/roots.ts\`: each surface a polynomial in t, roots isolated and bisected in float64)
  are the reference.
- **Evaluations** are the march's \`steps\`: every field evaluation, rejected relaxed steps included.
- A **false miss** is a ray with an analytic root before the far limit that the march calls a miss. A **false hit**
  is a hit on a ray with no root where the float64 field at the hit point exceeds twice the epsilon band
  (for the bound ellipsoid the bound, so that count can only be low).
- **Depth error** is |t − root| in pixel footprints at the root (pixel angle · root), over hits with a root; a hit's t
  is t + f/L of its last sample (see "Where a hit puts the surface"). Grazing rays dominate the maximum: the band
  f ≤ ε·t lets the last sample stop ε·t / sin θ short of the surface.
- **GPU ms** is the median of ${results.frames} frames, each a draw followed by a one-texel \`readPixels\` that waits for it
  (wall time with \`performance.now()\`, i.e. \`gl.finish()\` semantics, not the timer query), every row in this one run.
  The four marchers of a (scene, ε, MAX_STEPS) group are timed frame by frame in turn, so a load that comes and
  goes on the machine (two cores, shared) falls on all four alike; single rows still carry noise of a millisecond or so.
- ε "half pixel" is half a pixel's angular footprint at this camera: 1 / (${Math.min(results.width, results.height)} · focal 2).
- Marchers: \`raymarch\` (ω = 1, the site's default), \`raymarchOverRelaxed\` with ω = 1.2 and 1.6 (Keinert et al. 2014,
  exact back-step), \`raymarchAutoRelaxed\` (Bán & Valasek 2023, β = 0.3).

## Targets

${table(['target', 'measured', 'verdict'], targets)}
${auto.saving < 0.25 ? `\nAutomatic relaxation falls short of 25 % where it does: its gain comes from long runs beside a surface (slope near 0);
head-on rays (slope −1) and the few evaluations a hit at a large ε needs leave it nothing to relax.\n` : ''}
## Speed-ups on sphere + ground plane

Mean evaluations per ray at MAX_STEPS = ${headlineSteps}, and the share fewer than ω = 1:

${speedups(headlineSteps)}

At MAX_STEPS = 64:

${speedups(64)}

${timeNote(auto, keinert)}

Over-relaxation with ω = 1.6 usually loses: after its first rejected step it continues at ω = 1, as Keinert et al.
prescribe, and every rejection costs an evaluation that is thrown away.

## Error against run time

![p99 depth error against mean evaluations and GPU ms, one series per marcher](error-vs-time.svg)

Each point is one ε, averaged over the four scenes at MAX_STEPS = ${headlineSteps}.

## Float32 extremes

${table(['case', 'marcher', 'rays with a root', 'false misses', 'hits'], far.map((r) => [`sphere at distance ${r.distance.toExponential(0)}, radius ${r.distance / 100}`, r.marcher, r.raysWithRoot, r.falseMisses, r.hits]))}

${table(['case', 'marcher', 'most evaluations on any ray', 'every ray a hit at t = 0'], inside.map((r) => ['camera inside a unit sphere', r.marcher, r.maxEvaluations, r.allHitAtZero ? 'yes' : 'no']))}

## Widgets

${widgetSection(widgets)}

## Where a hit puts the surface

${hitDepthSection(hitDepth)}

## The other benchmark files

${companionSection(results.companions)}

## Every row

${allRows}
`;
}
