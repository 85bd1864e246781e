// Measures a moving widget's frames and tells lib/frame-governor.ts about them. A frame's cost is
// the time from its draw call until the GPU fence after it signals. The browser paces animation
// frames without waiting for the GPU, so the interval between frames does not show a software
// rasterizer's cost, and llvmpipe's timer query reports a fraction of it (about 8 ms for a 70 ms
// frame of the hero); a fence signals when the work is done, which is what the reader waits for.
// When no motion has come for REST_MS the picture is at rest: one frame at full resolution follows
// if the last one was drawn smaller.
import { FrameBudget } from '../../lib/frame-governor.ts';

const REST_MS = 150;
/** At most this many frames are timed at once; a frame drawn while they are all pending goes untimed. */
const MAX_PENDING = 4;

/** A frame being timed: its fence, when it was drawn and the scale it was drawn at. */
type Pending = { fence: WebGLSync; drawnAt: number; scale: number };

export class FrameGovernor {
    private readonly budget = new FrameBudget();
    private restTimer: ReturnType<typeof setTimeout> | null = null;
    private drawnScale = 1;
    private pending: Pending[] = [];

    /** `redraw` schedules a frame (the widget's invalidate); `rested` runs each time the motion stops. */
    constructor(private readonly redraw: () => void, private readonly rested: () => void = () => {}) {}

    /** The drawing buffer's scale for the frame being drawn now: the base's resolutionScale(), called once a frame. */
    frameScale(): number {
        this.drawnScale = this.budget.scale;
        return this.drawnScale;
    }

    /** On a new context (the first, or one after a loss): fences of a lost context are gone. */
    reset(): void {
        this.pending = [];
    }

    /** The picture moved (a drag, a key): frames are drawn at the learnt scale until it rests. */
    moved(): void {
        this.budget.move();
        if (this.restTimer !== null) clearTimeout(this.restTimer);
        this.restTimer = setTimeout(() => this.rest(), REST_MS);
    }

    /** Runs a frame's draw calls on the canvas and times them (the base calls it; offscreen renders go untimed). */
    timed(gl: WebGL2RenderingContext, draw: () => void): void {
        this.collect(gl);
        const drawnAt = performance.now();
        draw();
        if (this.pending.length >= MAX_PENDING) return;
        const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
        if (fence) this.pending.push({ fence, drawnAt, scale: this.drawnScale });
        gl.flush(); // a fence is only reached once the commands before it are on their way
    }

    /** Feeds the frame times that have come back, oldest first. */
    private collect(gl: WebGL2RenderingContext): void {
        while (this.pending.length > 0) {
            const next = this.pending[0];
            if (gl.getSyncParameter(next.fence, gl.SYNC_STATUS) !== gl.SIGNALED) return;
            this.budget.measured(performance.now() - next.drawnAt, next.scale);
            gl.deleteSync(next.fence);
            this.pending.shift();
        }
    }

    private rest(): void {
        this.restTimer = null;
        this.budget.rest();
        this.rested();
        if (this.drawnScale < 1) this.redraw();
    }
}
