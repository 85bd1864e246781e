// The widget section of bench/REPORT.md: one row per widget, its frame after an input against its
// bare frame, with the ratio's interval and what the row's frames showed of a broken baseline.
import { fixed, pct, table } from './markdown.ts';
import { INTERVAL_LEVEL, RESAMPLES } from './stats.ts';
import { BROKEN_BASELINE_RATIO, ROUNDS_PER_RUN, RUNS, SETTLE_FRAMES, type WidgetRow, brokenBaseline } from './widgets.ts';

const levelName = `${Math.round(100 * INTERVAL_LEVEL)} %`;

/** What the knob column says beside the knob: linked figures, second pictures, and anything that was not a clean frame. */
function notes(w: WidgetRow): string[] {
    return [
        w.linked.length > 0 ? `its input frames also draw ${w.linked.join(', ')}, linked to it` : '',
        w.secondPictures.length > 0 ? `its bare frames also repaint its ${w.secondPictures.join(', ')}, a program of its own` : '',
        w.lost > 0 ? `**${w.lost} frames in a lost context**` : '', w.resized > 0 ? `**${w.resized} frames at another size than the bare frame's**` : '',
        w.undrawn > 0 ? `**${w.undrawn} frames drew nothing**` : '',
        w.queuedUnseen > 0 ? `**${w.queuedUnseen} input frames began before the work their handler queued could be timed**` : '',
        w.logged.length > 0 ? `**the page logged ${w.logged.length} errors or warnings meanwhile**, first \`${w.logged[0].slice(0, 160)}\`` : '',
    ].filter(Boolean);
}

export function widgetSection(widgets: WidgetRow[]): string {
    if (widgets.length === 0) return 'No widgets were found.';
    const broken = widgets.filter(brokenBaseline);
    const rows = widgets.map((w) => [w.page, w.widget, `${w.width} × ${w.height}${w.governedScale === null ? '' : ` (governed, scale ${fixed(w.governedScale)})`}`,
        notes(w).length > 0 ? `${w.knob} (${notes(w).join(', ')})` : w.knob, fixed(w.inputMs), fixed(w.bareMs),
        `${fixed(w.ratio.median, 3)}× [${fixed(w.ratio.interval.low, 3)}–${fixed(w.ratio.interval.high, 3)}]${brokenBaseline(w) ? ' **broken baseline**' : ''}`,
        fixed(w.jsMs), w.exhaustedShare === null ? '—' : pct(w.exhaustedShare)]);
    return `Every \`figure[data-widget]\` of the built pages, at its canvas size in a 1100 × 900 window, on pages served
cross-origin isolated (so \`performance.now()\` counts in steps of 5 µs). The widget ratios are reported, not judged against a
target: the browser's own handling of a moved slider (1.04–1.06× of the bare frame, timed alone in earlier runs of this bench)
and the swing between two runs of the same code (0.03–0.05) are the same size as a widget's own work (1.01–1.09×).

- An **input** frame is the frame as the reader gets it. Between two frames, in a task as a reader's event comes, the bench
  moves a knob the way a reader does (\`stepUp()\`/\`stepDown()\` and an \`input\` event on the figure's first slider whose change
  leaves the composed source alone, else its first slider; without sliders a \`change\` between two radio buttons, else an arrow
  key on the canvas; the knob column names it), so the widget's handler runs (state, readouts, overlays); in the next frame a
  marker animation-frame callback starts the clock, the widget draws, and a last callback reads one texel of every picture back
  with \`readPixels\`, which waits for the GPU. Work the handler leaves to a later task (a timer, a promise) runs before the frame
  and holds it back, so it is counted in: the time to a timer the bench queues after the handler, beyond that timer's latency in
  the bare frames.
- The **bare** frame is the baseline: one draw call of the very program object the widget's last frame drew with, in the
  widget's own context and on its own canvas, with the uniform values that frame set, the textures it left bound and its
  buffer size (\`scripts/bench/in-page.ts\`), and the same readback. Only the widget's own work tells the two apart: a program
  compiled again from the same source read up to 15 % apart from its widget, in either direction, from run to run. Where an
  input also redraws a linked figure (the stepper's and first light's shared knobs), the bare frame draws that figure's last
  program too; where a widget draws a second picture with a program of its own (the look-at camera's outside view), the bare
  frame repaints it with the shapes it last drew (its draw calls, without the JavaScript that makes the shapes).
- A **governed** widget (one with a frame governor, \`lib/frame-governor.ts\`) draws moving frames smaller, at a scale it learns
  from their GPU time, and at rest one frame at full size. Before it is timed its knob moves in ${SETTLE_FRAMES} animation frames in a
  row, as a hand drags it, and the scale its governor settles at is then held, the widget kept moving as in a drag
  (\`scripts/bench/pin-governor.ts\`), so its frames and the bare frames draw the same buffer, the one the size column gives.
- Every timed frame starts after two idle animation frames. The two kinds take turns in ${RUNS} runs of ${ROUNDS_PER_RUN} rounds, each round in
  an order shuffled anew (seeded, the same in every bench run), since a frame leaves after-effects on the next. The **ratio** is
  the median over every round of the input frame over the bare frame timed moments apart, so that what drifts between rounds
  cancels; in square brackets its ${levelName} interval, the middle ${levelName} of the medians of ${RESAMPLES} resamplings of the runs, whole runs
  drawn with replacement (\`scripts/bench/stats.ts\`). It tells how closely this run knows its median, not how another run would
  read. The ms columns are medians over every frame.
- **JS ms** is the main thread's work per input: the handler, the work it queued, and the frame's callbacks up to the readback
  (the widget's draw calls issued, not waited for; a linked figure's too).
- A **broken baseline** is a ratio below ${BROKEN_BASELINE_RATIO}× (a widget cannot draw its own program faster than the program alone), or an
  input frame drawn at another buffer size than the bare frame's or in a lost context; the knob column also names frames
  that drew nothing and what the page logged while the widget was measured.${broken.length > 0 ? ` **In this run: ${broken.map((w) => w.widget).join(', ')}.**` : ' None in this run.'}
- **Exhausted rays** is the share of out-of-steps rays in the widget's \`RAW_OUTPUT\` at its canvas's full size, where it has one.

${table(['page', 'widget', 'size', 'knob', 'input ms', 'bare ms', `input over bare [${levelName} interval]`, 'JS ms', 'exhausted rays (RAW_OUTPUT)'], rows)}`;
}
