// Measures a moving widget's frames and tells lib/frame-governor.ts about them. Each moving frame
// drawn on the canvas that the budget asks to time (every one, or one in a few of a picture far
// within its budget) is followed by a GPU fence, and its cost is its own GPU work, from the later of
// its draw and the previous fence's signal to its own (lib/frame-governor.ts FenceClock). The
// browser paces animation frames without waiting for the GPU, so the interval between frames does
// not show a software rasterizer's cost, and llvmpipe's timer query reports a fraction of it (about
// 8 ms for a 70 ms frame of the hero). A fence's state changes only between tasks, so while fences
// wait a short timer looks at them: a signal is seen within a few milliseconds, not at the next
// frame's draw, with no busy loop and no wait that would hold the page up.
// When no motion has come for REST_MS the picture is at rest: one frame at full resolution follows
// if the last one was drawn smaller.
import { FenceClock, FrameBudget } from '../../lib/frame-governor.ts';

const REST_MS = 150;
/** How often waiting fences are looked at; browsers stretch nested timers to 4 ms. */
const POLL_MS = 2;

export class FrameGovernor {
    private readonly budget = new FrameBudget();
    private restTimer: ReturnType<typeof setTimeout> | null = null;
    private lastMove = 0;
    private pollTimer: ReturnType<typeof setTimeout> | null = null;
    private drawnScale = 1;
    private gl: WebGL2RenderingContext | null = null;
    private readonly clock = new FenceClock<WebGLSync>((fence) => this.gl?.deleteSync(fence));

    /** `redraw` schedules a frame (the widget's invalidate); `rested` runs each time the motion stops. */
    constructor(private readonly redraw: () => void, private readonly rested: () => void = () => {}) {}

    /** The drawing buffer's scale for the frame being drawn now: the base's resolutionScale(), called once a frame. */
    frameScale(): number {
        this.drawnScale = this.budget.scale;
        return this.drawnScale;
    }

    /** True from a move until the rest that follows it. */
    get moving(): boolean {
        return this.restTimer !== null;
    }

    /** On a new context (the first, or one after a loss): fences of a lost context are gone. */
    reset(): void {
        this.clock.clear();
    }

    /** The picture moved (a drag, a key): frames are drawn at the learnt scale until it rests. */
    moved(): void {
        this.budget.move();
        this.lastMove = performance.now();
        this.restTimer ??= setTimeout(() => this.restOrWait(), REST_MS);
    }

    /** Runs a frame's draw calls on the canvas and times them if the budget asks (the base calls it; offscreen renders go untimed). */
    timed(gl: WebGL2RenderingContext, draw: () => void): void {
        this.gl = gl;
        this.collect();
        const drawnAt = performance.now();
        draw();
        const fence = this.budget.timesFrame() ? gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0) : null;
        if (!fence) return gl.flush();
        this.clock.drawn(fence, drawnAt, this.drawnScale);
        gl.flush(); // a fence is only reached once the commands before it are on their way
        this.poll();
    }

    /** Looks at the waiting fences again in a moment, as long as any wait. */
    private poll(): void {
        if (this.pollTimer !== null || this.clock.waiting === 0) return;
        this.pollTimer = setTimeout(() => {
            this.pollTimer = null;
            this.collect();
            this.poll();
        }, POLL_MS);
    }

    /** Feeds the frame times that have come back, oldest first. */
    private collect(): void {
        const gl = this.gl;
        if (!gl) return;
        const signalled = (fence: WebGLSync) => gl.getSyncParameter(fence, gl.SYNC_STATUS) === gl.SIGNALED;
        for (const frame of this.clock.seen(signalled, performance.now())) this.budget.measured(frame.ms, frame.scale);
    }

    // One timer for a whole drag, not one set and cleared at every move: it waits again for what is left.
    private restOrWait(): void {
        const left = this.lastMove + REST_MS - performance.now();
        if (left > 0) this.restTimer = setTimeout(() => this.restOrWait(), left);
        else this.rest();
    }

    private rest(): void {
        this.restTimer = null;
        this.budget.rest();
        this.rested();
        if (this.drawnScale < 1) this.redraw();
    }
}
