// For widgets whose frames are costly on a software rasterizer (Level 5): while the reader keeps
// changing a knob the picture is drawn with fewer pixels, and once the knobs rest for a moment one
// full-resolution frame follows, so every still (and every saved PNG) is sharp.
export const MOVING_RESOLUTION_SCALE = 0.5;
const REST_MS = 250;

export class Settle {
    private timer: number | undefined;
    private changing = false;

    /** onRest runs once the knobs have rested: the widget draws its full-resolution frame there. */
    constructor(private readonly onRest: () => void) {}

    /** Call on every state change the reader makes. */
    moved(): void {
        this.changing = true;
        clearTimeout(this.timer);
        this.timer = window.setTimeout(() => {
            this.changing = false;
            this.onRest();
        }, REST_MS);
    }

    /** What resolutionScale() returns: fewer pixels only while knobs move. */
    get scale(): number {
        return this.changing ? MOVING_RESOLUTION_SCALE : 1;
    }
}
