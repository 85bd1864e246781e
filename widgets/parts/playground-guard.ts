// The reader's code is untrusted: a program is on trial from the moment it is adopted until its
// first frame has finished in time, and a little after (a lost context is reported late). A loss,
// or a frame too slow, in that window blames the program: the picture goes back to the last one
// that drew in time, and the blamed source never runs again (not from a reload, not from a link)
// until the reader asks for it.
import { playgroundStore } from './playground-store.ts';

/** A first frame slower than this is a frame that stops the page. */
export const FRAME_LIMIT_MS = 3000;
/** A loss this long after a program's first frame is still laid at its door. */
const LOSS_GRACE_MS = 2000;

export class ProgramGuard {
    private onTrial: { source: string; passedAt: number | null } | null = null;
    /** The source that stopped the GPU or the page, kept from running until the reader asks. */
    blocked: string | null;

    constructor() {
        // A trial still recorded when the page opens never finished: the page stopped under it.
        this.blocked = playgroundStore.trial;
    }

    /** The last source that drew in time, from an earlier visit. */
    get lastGood(): string | null {
        return playgroundStore.good;
    }

    start(source: string): void {
        this.onTrial = { source, passedAt: null };
        playgroundStore.trial = source;
    }

    /** Whether source still waits for its first frame. */
    waiting(source: string): boolean {
        return this.onTrial?.source === source && this.onTrial.passedAt === null;
    }

    /** The first frame finished after `ms`: in time, the source is the one to return to; too slow, it is blamed. */
    drew(source: string, ms: number): boolean {
        if (!this.waiting(source)) return true;
        if (ms > FRAME_LIMIT_MS) {
            this.blame();
            return false;
        }
        this.onTrial = { source, passedAt: performance.now() };
        playgroundStore.good = source;
        playgroundStore.trial = null;
        return true;
    }

    /** The context was lost: the blamed source, or null when no program was on trial. */
    lost(): string | null {
        const trial = this.onTrial;
        if (!trial || (trial.passedAt !== null && performance.now() - trial.passedAt > LOSS_GRACE_MS)) return null;
        this.blame();
        return trial.source;
    }

    /** The reader asks to run the blocked source once more. */
    release(): void {
        this.blocked = null;
        playgroundStore.trial = null;
    }

    private blame(): void {
        this.blocked = this.onTrial!.source;
        playgroundStore.trial = this.blocked;
        if (playgroundStore.good === this.blocked) playgroundStore.good = null;
        this.onTrial = null;
    }
}
