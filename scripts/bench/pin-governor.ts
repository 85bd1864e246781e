// The benchmark's code for a governed widget, run inside its page (passed to page.evaluate, so it is
// self-contained): the widget is held at the scale its governor settles at, so its timed frames and
// the bare program that replays them (./bare-frame.ts) draw a buffer of one size.
import type { FrameGovernor } from '../../widgets/parts/frame-governor.ts';
import type { BenchWindow } from './in-page.ts';

/**
 * A widget that declares a frame governor draws moving frames at a scale it learns, and at rest one
 * frame at full size. The knob moves in `frames` animation frames in a row, as a hand drags it, so the
 * governor times them and settles; then the scale it learnt is held for every frame from now on and
 * its rest never comes (a rest frame at full size would land among the timed ones), so the widget's frames
 * and the bare frames, sized after them, draw the same buffer. The widget and its governor stay moving,
 * as in a drag: the governor goes on timing the frames its budget asks for, and what the widget leaves
 * for the rest (the renderer's count, the outside view's faint spheres) is not timed, as a dragging hand
 * does not wait for it. Returns the scale, or null without a governor.
 */
export async function pinGovernor(frames: number): Promise<number | null> {
    const w = window as BenchWindow;
    const figure = w.benchKnob!.figure;
    const governor = (window.signedDistance.widgets.get(figure) as unknown as { governor: FrameGovernor | null }).governor;
    if (!governor) return null;
    for (let i = 0; i < frames; i++) {
        w.benchPress!();
        await new Promise((resolve) => requestAnimationFrame(resolve));
    }
    const scale = governor.frameScale(); // still moving: the learnt scale
    governor.frameScale = () => scale;
    governor.moved = () => {};
    // Its rest timer, once it fires, leaves the governor moving: its `moving` stays true and its budget learning.
    (governor as unknown as { rest(): void }).rest = () => {};
    await new Promise((resolve) => setTimeout(resolve, 500)); // the last move's timer fires
    return scale;
}
