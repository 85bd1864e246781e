// Measures a moving widget's frames and tells lib/frame-governor.ts about them. A frame's cost is
// its GPU time where the browser has EXT_disjoint_timer_query_webgl2; otherwise the time from its
// draw call to the GPU's fence after it signalling (the browser paces animation frames without
// waiting for the GPU, so the interval between frames does not show a software rasterizer's cost).
// When no motion has come for REST_MS the picture is at rest: one frame at full resolution follows
// if the last one was drawn smaller.
import { FrameBudget } from '../../lib/frame-governor.ts';

const REST_MS = 150;
/** At most this many frames are timed at once; a frame drawn while they are all pending goes untimed. */
const MAX_PENDING = 4;

type TimerQuery = { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number };
/** A frame being timed, with the scale it was drawn at. */
type Pending = ({ query: WebGLQuery } | { fence: WebGLSync; drawnAt: number }) & { scale: number };

export class FrameGovernor {
    private readonly budget = new FrameBudget();
    private restTimer: ReturnType<typeof setTimeout> | null = null;
    private drawnScale = 1;
    private timer: TimerQuery | null = null;
    private pending: Pending[] = [];
    private active: WebGLQuery | null = null;
    private drawnAt = 0;

    /** `redraw` schedules a frame (the widget's invalidate); `rested` runs each time the motion stops. */
    constructor(private readonly redraw: () => void, private readonly rested: () => void = () => {}) {}

    /** The drawing buffer's scale for the frame being drawn now: a widget's resolutionScale(), which the base calls once a frame. */
    frameScale(): number {
        this.drawnScale = this.budget.scale;
        return this.drawnScale;
    }

    /** Called on the widget's context, and again after a loss: finds the timer query. */
    attach(gl: WebGL2RenderingContext): void {
        this.timer = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQuery | null;
        this.pending = [];
        this.active = null;
    }

    /** The picture moved (a drag, a key): frames are drawn at the learnt scale until it rests. */
    moved(): void {
        this.budget.move();
        if (this.restTimer !== null) clearTimeout(this.restTimer);
        this.restTimer = setTimeout(() => this.rest(), REST_MS);
    }

    /** Runs a frame's draw calls and times them on the GPU; an offscreen render (a readback, a test) is not a frame and goes untimed. */
    timed(gl: WebGL2RenderingContext, draw: () => void): void {
        if (gl.getParameter(gl.FRAMEBUFFER_BINDING) !== null) return draw();
        this.begin(gl);
        draw();
        this.end(gl);
    }

    private begin(gl: WebGL2RenderingContext): void {
        this.collect(gl);
        this.drawnAt = performance.now();
        if (this.timer && this.pending.length < MAX_PENDING) {
            this.active = gl.createQuery();
            gl.beginQuery(this.timer.TIME_ELAPSED_EXT, this.active);
        }
    }

    private end(gl: WebGL2RenderingContext): void {
        if (this.timer && this.active) {
            gl.endQuery(this.timer.TIME_ELAPSED_EXT);
            this.pending.push({ query: this.active, scale: this.drawnScale });
            this.active = null;
        } else if (!this.timer && this.pending.length < MAX_PENDING) {
            const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
            if (fence) this.pending.push({ fence, drawnAt: this.drawnAt, scale: this.drawnScale });
        }
        gl.flush(); // a fence is only reached once the commands before it are on their way
    }

    /** Feeds the frame times that have come back, oldest first; a disjoint (the GPU was interrupted) throws timer results away. */
    private collect(gl: WebGL2RenderingContext): void {
        const disjoint = this.timer ? (gl.getParameter(this.timer.GPU_DISJOINT_EXT) as boolean) : false;
        while (this.pending.length > 0) {
            const next = this.pending[0];
            if ('query' in next) {
                if (!gl.getQueryParameter(next.query, gl.QUERY_RESULT_AVAILABLE)) return;
                if (!disjoint) this.budget.measured((gl.getQueryParameter(next.query, gl.QUERY_RESULT) as number) / 1e6, next.scale);
                gl.deleteQuery(next.query);
            } else {
                if (gl.getSyncParameter(next.fence, gl.SYNC_STATUS) !== gl.SIGNALED) return;
                this.budget.measured(performance.now() - next.drawnAt, next.scale);
                gl.deleteSync(next.fence);
            }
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
