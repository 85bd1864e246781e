// The widget and hit-depth sections of bench/REPORT.md, and the widget target's verdict.
import type { HitDepthRow } from './hit-depth.ts';
import { BROKEN_BASELINE_RATIO, PAIRS_PER_RUN, RUNS, SUSPECT_MOVES, type WidgetRow } from './widgets.ts';

const fixed = (x: number, digits = 2) => x.toFixed(digits);
const pct = (x: number) => `${(100 * x).toFixed(1)} %`;

function table(header: string[], body: (string | number)[][]): string {
    return [`| ${header.join(' | ')} |`, `| ${header.map(() => '---').join(' | ')} |`, ...body.map((r) => `| ${r.join(' | ')} |`)].join('\n');
}

const broken = (widgets: WidgetRow[]) => widgets.filter((w) => w.ratio < BROKEN_BASELINE_RATIO);
const over = (widgets: WidgetRow[]) => widgets.filter((w) => w.ratio > 1.1);

/** The target row: every widget within 1.10× of its shader alone; a broken baseline is no result. */
export function widgetTarget(widgets: WidgetRow[]): string[] {
    const slow = over(widgets);
    const bad = broken(widgets);
    const measured = widgets.length === 0 ? 'no widgets found'
        : `${slow.length === 0 ? 'none over 1.10×' : slow.map((w) => `${w.widget} ${fixed(w.ratio)}× (${fixed(w.ratioLow)}–${fixed(w.ratioHigh)})`).join(', ')}`
            + `${bad.length > 0 ? `; broken baseline (below ${BROKEN_BASELINE_RATIO}×): ${bad.map((w) => w.widget).join(', ')}` : ''} (${widgets.length} widgets)`;
    const verdict = widgets.length === 0 || bad.length > 0 ? '**not measured** (broken baseline)' : slow.length === 0 ? 'met' : '**missed**';
    return ['every widget\'s frame within 1.10× of its shader alone', measured, verdict];
}

export function widgetSection(widgets: WidgetRow[]): string {
    if (widgets.length === 0) return 'No widgets were found.';
    const rows = widgets.map((w) => [w.page, w.widget, `${w.width} × ${w.height}`, w.undrawn > 0 ? `${w.knob} (**${w.undrawn} frames drew nothing**)` : w.knob, fixed(w.widgetMs), fixed(w.bareMs),
        w.ratio < BROKEN_BASELINE_RATIO ? `${fixed(w.ratio)}× **broken baseline**` : `${fixed(w.ratio)}×`, `${fixed(w.ratioLow)}–${fixed(w.ratioHigh)}`,
        fixed(w.handlerMs), fixed(w.beforeDrawMs), fixed(w.forcedLayoutMs, 3), fixed(w.cleanReadMs, 3), fixed(w.lookupMs, 3),
        `${(w.bytesPerFrame / 1024).toFixed(1)} KiB`, fixed(w.compileMs, 1), w.sourceLines, w.exhaustedShare === null ? '—' : pct(w.exhaustedShare)]);
    return `Every \`figure[data-widget]\` of the built pages, at its canvas size in a 1100 × 900 window. The baseline is a bare
canvas added to the **same page**, on screen over the widget's canvas (so both run in the front tab and are composited
alike), that replays the widget's composed program with the widget's uniform values at its drawing-buffer size
(\`scripts/bench/in-page.ts\`).

- A **widget frame** is the frame as the reader gets it: in one animation frame the bench moves a knob the way a reader
  does (\`stepUp()\`/\`stepDown()\` and an \`input\` event on the figure's first slider whose change leaves the composed source
  alone, else its first slider; without sliders a \`change\` between two radio buttons, else an arrow key on the canvas;
  the knob column names it), so the widget's own handler runs (state, readouts, overlays, scheduling); the next
  animation frame's callbacks then run in order (a marker that starts the clock, the widget's draw, a one-texel
  \`readPixels\` that waits for the GPU). Its ms are the handler's plus that frame's, up to the readback's return.
- A **bare frame** is the same: a marker, then a draw of the replayed program and the same one-texel readback.
- Widget and bare frames alternate (the order flipping every pair) in ${RUNS} runs of ${PAIRS_PER_RUN} pairs; each run's ratio is the
  median widget frame over the median bare frame. The table gives medians over every frame, the median ratio over the
  runs and the runs' spread. A ratio below ${BROKEN_BASELINE_RATIO}× cannot be a result (a widget cannot draw its own shader faster than the
  shader alone): it is reported as a **broken baseline**.
- **handler ms** is the knob's input handler; **before draw** is the handler plus the frame's JS up to its first draw call.
- The suspects, each timed alone over ${SUSPECT_MOVES} knob moves: **forced layout** is reading the canvas's \`clientWidth\` right after
  the handler changed the readouts (what the frame's resize check does), against **clean read**, the same read again;
  **lookup** is the frame's program lookup (\`useProgram\`: compose the whole source for the current defines, find it in the
  cache by that string, bind it). **alloc / frame** is the JS heap a widget frame allocates beyond a bare frame's (V8's
  sampling heap profiler, 256-byte interval, collected objects included, over ${SUSPECT_MOVES} frames each).
- Compile + link is one compile of the composed source with a unique comment appended, so no program cache answers.

${table(['page', 'widget', 'size', 'knob', 'widget ms', 'bare ms', 'ratio', 'runs', 'handler ms', 'before draw ms', 'forced layout ms', 'clean read ms', 'lookup ms', 'alloc / frame', 'compile + link ms', 'composed lines', 'exhausted rays (RAW_OUTPUT)'], rows)}`;
}

export function hitDepthSection(rows: HitDepthRow[]): string {
    const cell = (x: { p99: number; past: number }) => `${fixed(x.p99)} (${x.past} past)`;
    return `Where a hit puts the surface, in the float64 twin against analytic roots (256 × 192 rays per reference scene, 320 on the
grazing plane; MAX_STEPS = 512): p99 depth error in pixel footprints, and in brackets the hits placed past the root.
None of the three placements costs an evaluation. Every marcher reports **t + f/L**, one sphere step past its last sample:
the field's Lipschitz bound proves it never passes the first root (\`marchSurfaceDepth\` in \`shaders/march/march.glsl\`),
but it gains little on a grazing ray, where f is ε·t and the gap ε·t / sin θ. The **secant** root of the last two samples is
exact on a plane, but a field that curves away from the ray (the thin torus, a silhouette over the ground) carries it past
the surface, and no two samples can prove otherwise, so the library does not use it.

${table(['scene', 'ε', 'hits', 'last sample t', 't + f/L (reported)', 'secant'], rows.map((r) => [r.scene, r.epsilonLabel, r.hits, cell(r.last), cell(r.sphereStep), cell(r.secant)]))}`;
}
