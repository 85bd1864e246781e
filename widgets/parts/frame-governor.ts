// Measures a moving widget's frames and tells lib/frame-governor.ts about them: the GPU time of each
// draw where the widget times it and the browser has EXT_disjoint_timer_query_webgl2, the interval
// between consecutive frames otherwise. When no motion has come for REST_MS the picture is at rest,
// and one frame at full resolution follows if the last one was drawn smaller.
import { FrameBudget } from '../../lib/frame-governor.ts';

const REST_MS = 150;
/** Frames further apart than this are not back to back, so their interval says nothing about cost. */
const LONGEST_INTERVAL_MS = 250;

type TimerQuery = { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number };

export class FrameGovernor {
    private readonly budget = new FrameBudget();
    private restTimer: ReturnType<typeof setTimeout> | null = null;
    private lastFrameAt = 0;
    private drawnScale = 1;
    private timer: TimerQuery | null = null;
    private pending: WebGLQuery[] = [];
    private active: WebGLQuery | null = null;

    /** `redraw` schedules a frame (the widget's invalidate). */
    constructor(private readonly redraw: () => void) {}

    /**
     * The drawing buffer's scale for the frame being drawn now: a widget's resolutionScale(), which
     * the base calls once a frame. Without a GPU timer the time since the last frame is its cost.
     */
    frameScale(): number {
        const now = performance.now();
        if (!this.timer && this.lastFrameAt > 0 && now - this.lastFrameAt < LONGEST_INTERVAL_MS) this.budget.measured(now - this.lastFrameAt);
        this.lastFrameAt = now;
        this.drawnScale = this.budget.scale;
        return this.drawnScale;
    }

    /** Called by a widget that times its draw (begin/end), on its context and again after a loss: finds the timer query. */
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

    /** Around the draw call of a frame, where the widget owns its draw: times it on the GPU if the browser can. */
    begin(gl: WebGL2RenderingContext): void {
        this.collect(gl);
        if (this.timer && this.pending.length < 4) {
            this.active = gl.createQuery();
            gl.beginQuery(this.timer.TIME_ELAPSED_EXT, this.active);
        }
    }

    end(gl: WebGL2RenderingContext): void {
        if (!this.timer || !this.active) return;
        gl.endQuery(this.timer.TIME_ELAPSED_EXT);
        this.pending.push(this.active);
        this.active = null;
    }

    /** Feeds the GPU times that have come back; a disjoint (the GPU was interrupted) throws them away. */
    private collect(gl: WebGL2RenderingContext): void {
        if (!this.timer) return;
        const disjoint = gl.getParameter(this.timer.GPU_DISJOINT_EXT) as boolean;
        while (this.pending.length > 0 && gl.getQueryParameter(this.pending[0], gl.QUERY_RESULT_AVAILABLE)) {
            const query = this.pending.shift()!;
            if (!disjoint) this.budget.measured((gl.getQueryParameter(query, gl.QUERY_RESULT) as number) / 1e6);
            gl.deleteQuery(query);
        }
    }

    private rest(): void {
        this.restTimer = null;
        this.lastFrameAt = 0;
        this.budget.rest();
        if (this.drawnScale < 1) this.redraw();
    }
}
