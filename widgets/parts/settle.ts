// For widgets whose frames are costly on a software rasterizer (Level 5): while the reader keeps
// changing a knob the picture is drawn with fewer pixels, and once the knobs rest for a moment one
// full-resolution frame follows, so every still (and every saved PNG) is sharp.
export const MOVING_RESOLUTION_SCALE = 0.5;
const REST_MS = 250;

export class Settle {
    private timer: number | undefined;
    private changing = false;
    /** Whether a coarse frame reached the screen since the last change. */
    private drawn = false;
    /** The rest came before any coarse frame did: the rest waits for one. */
    private waiting = false;

    /** onRest runs once the knobs have rested: the widget draws its full-resolution frame there. */
    constructor(private readonly onRest: () => void, private readonly onScreen: () => boolean) {}

    /** Call on every state change the reader makes. */
    moved(): void {
        this.changing = true;
        this.drawn = false;
        this.waiting = false;
        this.restLater();
    }

    /** Call when a frame reaches the screen. A slow machine may draw the first coarse frame after the rest was due; the rest then follows it. */
    drew(): void {
        if (!this.changing || this.drawn) return;
        this.drawn = true;
        if (this.waiting) {
            this.waiting = false;
            this.restLater();
        }
    }

    /** What resolutionScale() returns: fewer pixels only while knobs move. */
    get scale(): number {
        return this.changing ? MOVING_RESOLUTION_SCALE : 1;
    }

    private restLater(): void {
        clearTimeout(this.timer);
        this.timer = window.setTimeout(() => {
            // Off screen no frame comes: the rest need not wait for one.
            if (!this.drawn && this.onScreen()) {
                this.waiting = true;
                return;
            }
            this.changing = false;
            this.onRest();
        }, REST_MS);
    }
}
