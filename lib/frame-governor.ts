// How many pixels a moving picture can afford: while a figure animates or is dragged, the drawing
// buffer's scale follows the measured frame time toward a budget (33 ms, 30 frames a second);
// when the motion stops the scale is 1 again, so a still picture is always drawn at full resolution.
// The scale drawn is one of a few steps, not the learnt value itself: a new size reallocates the
// drawing buffer, and on llvmpipe the main thread waits for the GPU there (16.6 ms of every frame of
// the playing hero when the size followed every measurement), so the size holds while the learnt scale
// wanders inside a step.
// Pure logic; widgets/parts/frame-governor.ts measures the frames and asks for the still one.

export const GOVERNOR = {
    /** The frame time aimed at, in milliseconds. */
    budgetMs: 33,
    /** The smallest scale: below about a third the picture is too coarse to read while it moves. */
    minScale: 0.35,
    maxScale: 1,
    /** Frame times within this share of the budget leave the learnt scale alone, so it does not hunt. */
    deadband: 0.1,
    /** How much of the correction one frame makes: damped, since one slow frame may be noise. */
    gain: 0.3,
    /** Each drawn step is this share of the one above it (0.72 of its pixels). */
    stepRatio: 0.85,
    /** How far the learnt scale must pass a step's edge, as a share, before the drawn step changes. */
    hysteresis: 0.08,
    /** How many of the latest moving frames the cost is judged from: the cheapest of them, per pixel. */
    window: 5,
    /**
     * A moving picture at full size whose latest frame cost at most this share of the budget is timed only one
     * frame in `sparseEvery`: each timing puts a fence in the GPU's queue, which costs a frame of the look-at
     * camera (7 ms) about 0.1 ms, and such a picture has nothing to govern until its cost grows.
     */
    sparseShare: 0.5,
    sparseEvery: 4,
};

/** The scales a moving frame is drawn at, largest first: maxScale, then stepRatio apart, down to minScale. */
export const SCALE_STEPS: readonly number[] = (() => {
    const steps = [GOVERNOR.maxScale];
    while (steps[steps.length - 1] * GOVERNOR.stepRatio > GOVERNOR.minScale) steps.push(steps[steps.length - 1] * GOVERNOR.stepRatio);
    return [...steps, GOVERNOR.minScale];
})();

/**
 * The step to draw at for a learnt scale, from the one drawn now: it is kept while the learnt scale
 * stays within `hysteresis` of the band from it up to the next step; past that, the largest step
 * at or below the learnt scale, so a frame does not cost more than the learnt scale allows. The
 * learnt scale never passes maxScale, so reaching it is enough to leave the step below it.
 */
export function scaleStep(learnt: number, drawn: number): number {
    const index = SCALE_STEPS.indexOf(drawn);
    const above = index > 0 ? Math.min(SCALE_STEPS[index - 1] * (1 + GOVERNOR.hysteresis), GOVERNOR.maxScale) : Infinity;
    if (index >= 0 && learnt >= drawn * (1 - GOVERNOR.hysteresis) && learnt < above) return drawn;
    return SCALE_STEPS.find((step) => step <= learnt) ?? GOVERNOR.minScale;
}

export class FrameBudget {
    private learnt = GOVERNOR.maxScale;
    private drawn = GOVERNOR.maxScale;
    private moving = false;
    private perPixel: number[] = []; // the latest moving frames' ms over the square of their scale
    private sinceTimed = 0; // moving frames drawn untimed since the last timed one

    /** The scale to draw the next frame at: the learnt one's step while the picture moves, 1 once it is still. */
    get scale(): number {
        return this.moving ? this.drawn : GOVERNOR.maxScale;
    }

    /**
     * Whether the frame about to be drawn is to be timed. Still frames teach nothing and are not. Moving frames all
     * are, until `window` of them have been and the latest, drawn at full size, cost at most sparseShare of the
     * budget; from then on one in sparseEvery is, and every one again from the frame after a timed one that cost more.
     * Such cheap frames leave the GPU idle between them; where it lags, a timed frame is charged some of the untimed
     * ones' work before it, which only reads the picture costlier and times every frame again.
     */
    timesFrame(): boolean {
        if (!this.moving) return false;
        const latest = this.perPixel[this.perPixel.length - 1];
        const cheap = this.drawn === GOVERNOR.maxScale && this.perPixel.length >= GOVERNOR.window && latest <= GOVERNOR.sparseShare * GOVERNOR.budgetMs;
        this.sinceTimed = cheap ? (this.sinceTimed + 1) % GOVERNOR.sparseEvery : 0;
        return this.sinceTimed === 0;
    }

    /** The picture starts (or goes on) moving: frames from now on are drawn at the learnt scale's step. */
    move(): void {
        this.moving = true;
    }

    /**
     * The picture has come to rest: the next frame is drawn at full resolution. The learnt scale is kept
     * for the next motion; the frames' costs are not, as the scene may change before it.
     */
    rest(): void {
        this.moving = false;
        this.perPixel = [];
    }

    /**
     * Takes the time a moving frame took and the scale it was drawn at (a frame is timed a frame or
     * more later, when the scale may have moved on). Its cost goes with the number of pixels, the
     * square of the scale. A time is only ever too long (a fence is seen signalled late, after the
     * GPU's other work), so the frame's cost per pixel is the least of the latest `window` frames';
     * the scale that meets the budget at that cost is √(budget / cost); the learnt scale moves part of
     * the way there (damped, since the cost may really have changed) and stays in [minScale, maxScale].
     * Still frames teach nothing.
     */
    measured(frameMs: number, drawnAt = this.drawn): void {
        if (!this.moving || !(frameMs > 0) || !Number.isFinite(frameMs)) return;
        this.perPixel.push(frameMs / (drawnAt * drawnAt));
        if (this.perPixel.length > GOVERNOR.window) this.perPixel.shift();
        const cost = Math.min(...this.perPixel);
        const ratio = GOVERNOR.budgetMs / (cost * drawnAt * drawnAt);
        if (Math.abs(ratio - 1) <= GOVERNOR.deadband) return;
        const target = Math.sqrt(GOVERNOR.budgetMs / cost);
        const next = this.learnt * Math.pow(target / this.learnt, GOVERNOR.gain);
        this.learnt = Math.min(GOVERNOR.maxScale, Math.max(GOVERNOR.minScale, next));
        this.drawn = scaleStep(this.learnt, this.drawn);
    }
}

/** A frame whose fence has not been seen signalled yet: when it was drawn and the scale it was drawn at. */
type PendingFrame<F> = { fence: F; drawnAt: number; scale: number };
/** A moving frame's own GPU time, in milliseconds, and the scale it was drawn at. */
export type FrameTime = { ms: number; scale: number };

export const FENCES = {
    /** At most this many frames wait for their fences; a frame drawn beyond them pushes out the oldest. */
    maxPending: 8,
    /** A fence not seen signalled for this long (a lost context's never is) is given up, with every one after it. */
    giveUpMs: 2000,
};

/**
 * Turns GPU fences into each frame's own cost. A fence signals once every command before it is
 * done, so a frame queued behind earlier ones would be charged their work too: its own time starts
 * at the later of its draw and the previous fence's signal. Signals are seen by polling, and several
 * may be seen at one poll (while the GPU's thread is busy the page cannot look): frames seen together
 * share the time since the first of them could start. Generic in the fence, so it runs without a GPU.
 */
export class FenceClock<F> {
    private pending: PendingFrame<F>[] = [];
    private lastSignal = -Infinity;
    /** False after frames went unseen (pushed out or given up): the next signal then only restarts the chain. */
    private chained = true;

    constructor(private readonly release: (fence: F) => void = () => {}) {}

    /** How many frames wait for their fences. */
    get waiting(): number {
        return this.pending.length;
    }

    /** A frame was drawn at `drawnAt` and `fence` put after it. */
    drawn(fence: F, drawnAt: number, scale: number): void {
        if (this.pending.length >= FENCES.maxPending) this.drop(1);
        this.pending.push({ fence, drawnAt, scale });
    }

    /** Looks at the fences at time `now`, oldest first (they signal in order), and returns the times of the frames now done. */
    seen(signalled: (fence: F) => boolean, now: number): FrameTime[] {
        let done = 0;
        while (done < this.pending.length && signalled(this.pending[done].fence)) done++;
        if (done === 0) {
            if (this.pending.length > 0 && now - this.pending[0].drawnAt > FENCES.giveUpMs) this.drop(this.pending.length);
            return [];
        }
        const frames = this.pending.splice(0, done);
        for (const frame of frames) this.release(frame.fence);
        const start = Math.max(frames[0].drawnAt, this.lastSignal);
        const chained = this.chained;
        this.lastSignal = now;
        this.chained = true;
        if (!chained) return [];
        return frames.map((frame) => ({ ms: (now - start) / frames.length, scale: frame.scale }));
    }

    /** Forgets every waiting frame without releasing its fence (a lost context took them). */
    clear(): void {
        this.pending = [];
    }

    private drop(count: number): void {
        for (const frame of this.pending.splice(0, count)) this.release(frame.fence);
        this.chained = false;
    }
}
