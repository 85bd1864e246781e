// CPU work that follows a change but that the picture does not need before its draw call (the
// renderer's twin probe and its slice) runs in the frame that draws the change, once the draw is
// sent: the CPU works while the GPU draws, and both show in that frame. With no frame on its way
// (a figure off screen, without WebGL2 or between contexts) the work runs at once.

const waiting = new Map<object, () => void>();
let framesComing = 0;

/** Runs `work` now, or in the frame on its way if there is one; later work under the same key replaces it. */
export function inDrawingFrame(key: object, work: () => void): void {
    if (framesComing === 0) {
        waiting.delete(key);
        work();
    } else waiting.set(key, work);
}

/** Asks for the animation frame that draws a change: waiting work runs once `draw` has returned (or thrown). */
export function requestDrawingFrame(draw: () => void): void {
    framesComing++;
    requestAnimationFrame(() => {
        try {
            draw();
        } finally {
            framesComing--;
            runWaitingWork();
        }
    });
}

/** Whether work waits for the frame. */
export function workWaiting(): boolean {
    return waiting.size > 0;
}

/** Runs all waiting work now (a still drawn outside the frames, for Save PNG or print, shows every layer as it is). */
export function runWaitingWork(): void {
    const work = [...waiting.values()];
    waiting.clear();
    for (const run of work) run();
}
