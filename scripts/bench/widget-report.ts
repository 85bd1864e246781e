// The widget and hit-depth sections of bench/REPORT.md, and the widget target's verdict.
import type { HitDepthRow } from './hit-depth.ts';
import type { ThreadSpeedRow, ThreadSpeeds } from './raster-threads.ts';
import { BROKEN_BASELINE_RATIO, FAST_QUANTILE, MORE_RUNS, ROUNDS_PER_RUN, RUNS, SETTLE_FRAMES, SUSPECT_MOVES, type Spread, TARGET_RATIO, type WidgetRow } from './widgets.ts';
import { INTERVAL_LEVEL, RESAMPLES } from './stats.ts';

const fixed = (x: number, digits = 2) => x.toFixed(digits);
const pct = (x: number) => `${(100 * x).toFixed(1)} %`;
const spreadCell = (r: Spread) => `${fixed(r.median)}× (${fixed(r.low)}–${fixed(r.high)})`;
const brokenMark = (r: Spread) => (r.median < BROKEN_BASELINE_RATIO ? ' **broken baseline**' : '');
const ratioCell = (r: Spread) => `${spreadCell(r)}${brokenMark(r)}`;
/** A ratio with its interval before the runs' spread, to three digits where it is judged against the target. */
const intervalCell = (r: Spread, runs: number) => `${judged(r.median)} [${fixed(r.interval.low, 3)}–${fixed(r.interval.high, 3)}] (${fixed(r.low)}–${fixed(r.high)}${runs > RUNS ? `, ${runs} runs` : ''})`;
const levelName = `${Math.round(100 * INTERVAL_LEVEL)} %`;

function table(header: string[], body: (string | number)[][]): string {
    return [`| ${header.join(' | ')} |`, `| ${header.map(() => '---').join(' | ')} |`, ...body.map((r) => `| ${r.join(' | ')} |`)].join('\n');
}

const broken = (widgets: WidgetRow[]) => widgets.filter((w) => w.ratio.median < BROKEN_BASELINE_RATIO || w.forcedRatio.median < BROKEN_BASELINE_RATIO || w.resized > 0 || w.lost > 0);
const over = (widgets: WidgetRow[]) => widgets.filter((w) => w.ratio.median > TARGET_RATIO);
/** Over the target with all of its interval: more runs would not bring it within. */
const clearlyOver = (widgets: WidgetRow[]) => widgets.filter((w) => w.ratio.interval.low > TARGET_RATIO);
/** A ratio judged against the target, with the digit that shows why: 1.104× is over 1.10×, which two digits would hide. */
const judged = (x: number) => `${fixed(x, 3)}×`;

/** The lowest and highest of some ratios, e.g. `0.98–1.04`. */
const range = (values: number[]) => `${fixed(Math.min(...values))}–${fixed(Math.max(...values))}`;

/** The bare frame against itself over the widgets: the medians' lowest and highest, and the runs'. */
function selfRange(widgets: WidgetRow[]): string {
    return `${range(widgets.map((w) => w.selfRatio.median))}× (single runs ${range(widgets.flatMap((w) => [w.selfRatio.low, w.selfRatio.high]))}×)`;
}

const quantileName = `${Math.round(100 * FAST_QUANTILE)}th percentile`;

/** The widgets whose fast input frames are over 1.10× of the fast bare frames, and the bare frames' own range there. */
function fastOver(widgets: WidgetRow[]): string {
    const slow = widgets.filter((w) => w.fastRatio > TARGET_RATIO);
    return `${slow.length === 0 ? 'none over 1.10×' : slow.map((w) => `${w.widget} ${judged(w.fastRatio)}`).join(', ')}, the bare frame against itself ${range(widgets.map((w) => w.fastSelfRatio))}×`;
}

/** The target row: every widget's frame after an input within 1.10× of its shaders alone; a broken baseline is no result. */
export function widgetTarget(widgets: WidgetRow[]): string[] {
    const slow = over(widgets);
    const bad = broken(widgets);
    const measured = widgets.length === 0 ? 'no widgets found'
        : `${slow.length === 0 ? 'none over 1.10×' : slow.map((w) => `${w.widget} ${intervalCell(w.ratio, w.runs)}, with no input ${fixed(w.forcedRatio.median)}×`).join(', ')}`
            + `${bad.length > 0 ? `; broken baseline (below ${BROKEN_BASELINE_RATIO}×, or frames at another size than the bare frame's or in a lost context): ${bad.map((w) => w.widget).join(', ')}` : ''} (${widgets.length} widgets)`
            + `; the noise alone: the bare frame against itself read ${selfRange(widgets)}`
            + `; fast frames (the ${quantileName} of each kind): ${fastOver(widgets)}`
            + `; the knob alone (the browser's handling of the moved knob, with the bare frame) ${range(widgets.map((w) => w.knobRatio.median))}×, `
            + `the widget's own work (input over knob alone) ${range(widgets.map((w) => w.ownRatio.median))}×, fast frames ${range(widgets.map((w) => w.fastOwnRatio))}×`;
    const verdict = widgets.length === 0 || bad.length > 0 ? '**not measured** (broken baseline)' : slow.length === 0 ? 'met'
        : clearlyOver(widgets).length > 0 ? `**missed** (${clearlyOver(widgets).map((w) => w.widget).join(', ')} over with all of the ${levelName} interval)`
            : `**not settled**: over by the median, but every such interval reaches below 1.10×`;
    return ['every widget\'s frame after an input within 1.10× of its shaders alone', measured, verdict];
}

function overlayLines(widgets: WidgetRow[]): string {
    const lines = widgets.flatMap((w) => {
        if (w.overlay === null) return [];
        const { 'as-drawn': drawn, 'left-out': out, 'every-frame': every } = w.overlay;
        return [`- **${w.widget}**: input frame ${fixed(drawn.inputMs)} ms as drawn, ${fixed(out.inputMs)} ms left out, ${fixed(every.inputMs)} ms redrawn every frame; `
            + `the bare frame after it ${fixed(drawn.afterMs)}, ${fixed(out.afterMs)} and ${fixed(every.afterMs)} ms.`];
    });
    return lines.length === 0 ? '' : `\n\nA widget with an overlay or a second picture (a canvas of its own over or beside the picture) timed three ways, interleaved, ${RUNS * ROUNDS_PER_RUN} frames of each: `
        + `as the widget draws it (the stepper's only when what it shows changed; the outside view in full in every frame), left out, and redrawn in every frame as a drag redraws it. A 2D canvas `
        + `drawn in a frame is rastered and composited after it, so its cost shows in the frame after:\n\n${lines.join('\n')}`;
}

/** Each thread count's bare-frame times, in words. */
function threadSpeeds(threads: ThreadSpeeds): string {
    const name = (row: ThreadSpeedRow) => (row.threads === null ? 'with the default' : `with ${row.threads} thread${row.threads === 1 ? '' : 's'}`);
    return threads.rows.map((row) => `${name(row)} ${fixed(row.p10)}, ${fixed(row.p50)} and ${fixed(row.p90)} ms (${pct(row.fastShare)} fast)`).join('; ');
}

export function widgetSection(widgets: WidgetRow[], threads: ThreadSpeeds): string {
    if (widgets.length === 0) return 'No widgets were found.';
    const notes = (w: WidgetRow) => [w.lost > 0 ? `**${w.lost} frames in a lost context**` : '', w.undrawn > 0 ? `**${w.undrawn} frames drew nothing**` : '',
        w.queuedUnseen > 0 ? `**${w.queuedUnseen} input frames began before the work their handler queued could be timed**` : '', w.resized > 0 ? `**${w.resized} frames at another size than the bare frame's**` : '',
        w.alsoDrawn.length > 0 ? `its input frames also draw ${w.alsoDrawn.join(', ')}, linked to it` : '',
        w.companions.length > 0 ? `its bare frames also repaint its ${w.companions.join(', ')}, a program of its own` : '',
        w.logged.length > 0 ? `**the page logged ${w.logged.length} errors or warnings meanwhile**, first \`${w.logged[0].slice(0, 160)}\`` : ''].filter(Boolean);
    const rows = widgets.map((w) => [w.page, w.widget, `${w.width} × ${w.height}${w.governedScale === null ? '' : ` (governed, scale ${fixed(w.governedScale)})`}`,
        notes(w).length > 0 ? `${w.knob} (${notes(w).join(', ')})` : w.knob,
        fixed(w.inputMs), fixed(w.forcedMs), fixed(w.bareMs), w.linkedBareMs === null ? '—' : fixed(w.linkedBareMs), fixed(w.afterInputMs), fixed(w.afterForcedMs), `${intervalCell(w.ratio, w.runs)}${brokenMark(w.ratio)}`, `${fixed(w.inputPaintedMs)} / ${fixed(w.barePaintedMs)}: ${ratioCell(w.paintedRatio)}`, ratioCell(w.forcedRatio), spreadCell(w.selfRatio), `${fixed(w.fastRatio)}× (${fixed(w.fastSelfRatio)}×)`,
        spreadCell(w.knobRatio), `${intervalCell(w.ownRatio, w.runs)}, ${fixed(w.fastOwnRatio)}×`, fixed(w.handlerMs), fixed(w.queuedMs), fixed(w.beforeDrawMs), fixed(w.readoutLayoutMs, 3), fixed(w.cleanReadMs, 3), fixed(w.lookupMs, 3),
        `${(w.bytesPerFrame / 1024).toFixed(1)} KiB`, fixed(w.compileMs, 1), w.sourceLines, w.exhaustedShare === null ? '—' : pct(w.exhaustedShare)]);
    return `Every \`figure[data-widget]\` of the built pages, at its canvas size in a 1100 × 900 window. The baseline is a **bare
frame**: one draw call of the very program object the widget's last frame drew with, in the widget's own context and on its
own canvas, with the uniform values that frame set and the textures it left bound, at its drawing-buffer size
(\`scripts/bench/in-page.ts\`), read back as the widget's frames are. Only the widget's own work tells the two apart. A program
compiled again from the same source is not the same: in a canvas of its own, over the widget's, two runs put the landing hero
at 0.88× and 1.13× and reflections at 0.91× and 1.01×, and compiled again in the widget's own context the hero read 1.01× in
one run and 0.85× in the next, while each bare frame against itself read 0.99–1.00×. Every timed frame starts after two idle animation frames (the last frame's paint and
raster done) and runs from a marker animation-frame callback to a one-texel \`readPixels\` that waits for the GPU. The pages
are served cross-origin isolated, so \`performance.now()\` counts in steps of 5 µs (100 µs otherwise).

- An **input** frame is the frame as the reader gets it: between two frames (in a task, as a reader's event comes) the bench
  moves a knob the way a reader does (\`stepUp()\`/\`stepDown()\` and an \`input\` event on the figure's first slider whose
  change leaves the composed source alone, else its first slider; without sliders a \`change\` between two radio buttons,
  else an arrow key on the canvas; the knob column names it), so the widget's own handler runs (state, readouts, overlays,
  scheduling); the next frame's callbacks then run in order (the marker, the widget's draw, the readback). Its ms are the
  handler's, the **queued** work's and that frame's. Work the handler leaves to a later task (a timer, a promise) runs before the
  frame and holds it back: a timer the bench queues after the handler runs after it, and the time to that timer, beyond the same
  timer's latency in the forced frames, is the queued work (a frame that began before the timer ran is counted in the knob column).
- A **governed** widget (one with a frame governor, \`lib/frame-governor.ts\`) draws moving frames smaller, at a scale
  it learns from their GPU time, and at rest one frame at full size. Before it is timed, its knob moves in ${SETTLE_FRAMES} animation
  frames in a row, as a hand drags it, and the scale its governor settles at is then held for every frame, its rest held off
  and the widget kept moving, as in a drag (\`scripts/bench/pin-governor.ts\`): what it does only at rest (the renderer's cost
  count, the outside view's faint spheres) is left out of its frames. The **size** column gives the buffer every frame of the row was drawn at, and that scale.
  Each timed widget frame checks its buffer against the bare frame's, and its context: a frame of another size, or one whose context was lost (it draws nothing), marks the row a broken baseline, and the row names what the page logged meanwhile.
- An input that moves a knob two figures share (the stepper's and first light's march knobs, their shared ray) redraws
  both in the same frame, and the input frame waits for both: the knob column then names the other figure. A few input
  frames first find such linked figures; each gets a bare frame of its own, its last program drawn in its own context, and
  the **linked bare** frame draws every one and reads each canvas back. Such a row's ratio is its input frame over the
  linked bare frame: the work the input asks for, drawn bare. **bare ms** stays its own shader alone.
- A widget that draws a second picture with a WebGL2 program of its own (the look-at camera's outside view,
  \`widgets/parts/gl-shapes.ts\`) has that program in its baseline too: every bare frame also repaints that picture with
  the shapes it last drew (its draw calls, without the JavaScript that makes the shapes: that is the widget's own cost), and
  every frame, the widget's and the bare, reads both pictures back. Its **bare ms** counts both programs; the lines under the
  table give that picture's share of the input frame (left out, its input frame is the picture's program alone).
- A **forced** frame is the widget's frame with no input (\`invalidate()\`): no handler, no readout changes, the same draw.
- A **bare** frame is a draw of the replayed program and the same readback. **after input** is a bare frame timed in the
  frame after an input frame: what the readouts' and overlays' paint and raster, done after the input frame, and the
  widget's own draw cost the next one; **after forced** is the same after a forced frame (the widget's draw, no DOM change).
- **Through paint** times the input frame and the bare (or linked bare) frame on to the end of their frame's rendering update
  on the main thread (style, layout, paint, and the raster of a 2D canvas drawn in the frame), seen by a message posted at the
  readback: the main-thread cost of the readouts and overlays an input changed, which the readback comes before. The GPU's
  raster of the page's changed tiles and the composite still come after it; they show in **after input**.
- The kinds take turns in ${RUNS} runs of ${ROUNDS_PER_RUN} rounds, each round in an order shuffled anew (seeded, the same in every bench
  run): a frame leaves after-effects on the next ones, past the idle frames between them, and in an order that only turned round by
  round, where a kind mostly came after the same other kind, two identical input frames of smooth union read 0.095 ms apart on its
  2.3 ms frame (0.025 ms shuffled). Each ratio is taken round by round,
  between two frames timed moments apart, so that what drifts between rounds cancels; the **ratio** is the median over every
  round of the input frame over the bare (or linked bare) frame, **no input** that of the forced frame over the bare frame; in
  brackets the lowest and highest of the same median taken run by run. The table's ms are medians over every frame.
  In square brackets after a ratio judged against the target (and after **own**) is the ${levelName} interval of its median: the
  middle ${levelName} of the medians of ${RESAMPLES} resamplings of the runs, whole runs drawn with replacement, since a run's rounds
  share what the machine did while they were timed (\`scripts/bench/stats.ts\`). It tells how closely this run knows its median, not how a run
  on another day would read: two bench runs of the same code have read a cheap widget's ratio up to 0.11 apart. A widget whose interval holds 1.10× after ${RUNS} runs
  is timed for ${MORE_RUNS} runs more, and its row rests on all of them (it then names its run count). The target counts as
  **missed** where an interval lies wholly above 1.10×, and **not settled** where a median is above it but its interval reaches below. A ratio below ${BROKEN_BASELINE_RATIO}× cannot be a result (a widget
  cannot draw its own shader faster than the shader alone): it is reported as a **broken baseline**.
- **Bare against itself** is the bare frame timed a second time in every round, as a kind of its own, over the first: the same
  draw, so any distance from 1.00× is the timing's noise on this machine, the yardstick for how far the other ratios can be read.
- **Fast frames**: this machine draws the same frame at one of two speeds, and the page cannot choose which. They are llvmpipe's
  rasterizer threads, one per core by default (${threads.cores} here), sharing out the frame's tiles or one of them drawing nearly all:
  ${threads.figure}'s bare frame, drawn again and read back after two idle frames ${threads.frames} times in a browser started with
  each thread count (\`LP_NUM_THREADS\`, \`scripts/bench/raster-threads.ts\`), took at its 10th percentile, median and 90th percentile
  ${threadSpeeds(threads)}; fast is under
  ${fixed(threads.cutMs)} ms, midway between the one-thread median and the most-threads 10th percentile. A median over the default's
  frames compares mixtures of the two speeds, in proportions that change from run to run. The
  ${quantileName} of each kind lies among its fast frames: **fast frames** is that of the input frames over that of the
  bare (or linked bare) frames, in brackets the bare frames against themselves. It shows the widget's own work in the frames
  the machine drew at its faster speed, where the same work is a larger share of a shorter frame.
- **Knob alone**: the knob moved exactly as for an input frame, with its event stopped at the figure before any of the widget's
  listeners (and put back unheard after the frame), then the bare (or linked bare) frame, over that frame alone: what the browser's
  own handling of the moved knob adds to the frame (the control's new value and the event's way to the figure; its style, layout
  and paint come after the readback, as an input frame's do), which no widget can leave out.
  **Own** is the input frame over the knob alone, round by round: the widget's own work, its handler, frame and readouts; in
  brackets the runs' spread, then the same at the ${quantileName}.
- **handler ms** is the knob's input handler, **queued ms** the work it queued that the frame waited for; **before draw** is the two plus the frame's JS up to its first draw call.
- The suspects, each timed alone over ${SUSPECT_MOVES} knob moves: **readout layout** is reading the canvas's \`clientWidth\` right after
  the handler changed the readouts, which forces the style and layout pass their new text needs, against **clean read**, the
  same read again. No frame pays it before its draw call: the frame's size check (\`sizeDrawingBuffer\` in \`widgets/parts/input.ts\`)
  reads the size a ResizeObserver keeps, so the browser runs that pass after the frame's callbacks, while the GPU draws,
  and the readback that ends a timed frame comes before it: it is not in **input** but in **through paint**, and is given here alone. **lookup** is the frame's program lookup (\`programSpec\`
  and \`useProgram\`: the scene and defines for the state, the cache keyed by them, the program bound). **alloc / frame** is the JS heap an input frame allocates beyond
  a bare frame's (V8's sampling heap profiler, 256-byte interval, collected objects included, over ${SUSPECT_MOVES} frames each).
- Compile + link is one compile of the composed source with a unique comment appended, so no program cache answers.

${table(['page', 'widget', 'size', 'knob', 'input ms', 'forced ms', 'bare ms', 'linked bare ms', 'after input ms', 'after forced ms', `ratio [${levelName} interval] (runs)`, 'through paint: input / bare ms, ratio (runs)', 'no input (runs)', 'bare against itself (runs)', 'fast frames (bare against itself)', 'knob alone (runs)', `own: input over knob alone [${levelName} interval] (runs), fast frames`, 'handler ms', 'queued ms', 'before draw ms', 'readout layout ms', 'clean read ms', 'lookup ms', 'alloc / frame', 'compile + link ms', 'composed lines', 'exhausted rays (RAW_OUTPUT)'], rows)}${overlayLines(widgets)}`;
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
