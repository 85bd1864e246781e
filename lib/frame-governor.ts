// How many pixels a moving picture can afford: while a figure animates or is dragged, the drawing
// buffer's scale follows the measured frame time toward a budget (33 ms, 30 frames a second);
// when the motion stops the scale is 1 again, so a still picture is always drawn at full resolution.
// Pure logic; widgets/parts/frame-governor.ts measures the frames and asks for the still one.

export const GOVERNOR = {
    /** The frame time aimed at, in milliseconds. */
    budgetMs: 33,
    /** The smallest scale: below about a third the picture is too coarse to read while it moves. */
    minScale: 0.35,
    maxScale: 1,
    /** Frame times within this share of the budget leave the scale alone, so it does not hunt. */
    deadband: 0.1,
    /** How much of the correction one frame makes: damped, since one slow frame may be noise. */
    gain: 0.5,
};

export class FrameBudget {
    private learnt = GOVERNOR.maxScale;
    private moving = false;

    /** The scale to draw the next frame at: the learnt one while the picture moves, 1 once it is still. */
    get scale(): number {
        return this.moving ? this.learnt : GOVERNOR.maxScale;
    }

    /** The picture starts (or goes on) moving: frames from now on are drawn at the learnt scale. */
    move(): void {
        this.moving = true;
    }

    /** The picture has come to rest: the next frame is drawn at full resolution. The learnt scale is kept for the next motion. */
    rest(): void {
        this.moving = false;
    }

    /**
     * Takes the time a moving frame took and the scale it was drawn at (a frame is timed a frame or
     * more later, when the scale may have moved on). Its cost goes with the number of pixels, the
     * square of the scale, so the scale that would have met the budget is drawnAt·√(budget/time);
     * the learnt scale moves part of the way there (damped, since one slow frame may be noise) and
     * stays in [minScale, maxScale]. Still frames teach nothing.
     */
    measured(frameMs: number, drawnAt = this.learnt): void {
        if (!this.moving || !(frameMs > 0) || !Number.isFinite(frameMs)) return;
        const ratio = GOVERNOR.budgetMs / frameMs;
        if (Math.abs(ratio - 1) <= GOVERNOR.deadband) return;
        const target = drawnAt * Math.sqrt(ratio);
        const next = this.learnt * Math.pow(target / this.learnt, GOVERNOR.gain);
        this.learnt = Math.min(GOVERNOR.maxScale, Math.max(GOVERNOR.minScale, next));
    }
}
