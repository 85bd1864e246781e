// Keeps a page to at most MAX_LIVE_CONTEXTS live WebGL contexts: when a widget near the viewport
// needs one and all are taken, the widget that left the screen longest ago gives its context back
// (lost through WEBGL_lose_context) and is given it again when it returns.

export const MAX_LIVE_CONTEXTS = 8;

export type ContextHolder = {
    /** Whether the figure is on or near the screen now. */
    readonly visible: boolean;
    /** When the figure was last on or near the screen (performance.now()). */
    readonly lastSeen: number;
    /** Gives the context back; the holder restores it when it is visible again. */
    releaseContext(): void;
};

const live = new Set<ContextHolder>();

export function acquireContext(holder: ContextHolder): void {
    if (live.has(holder)) return;
    if (live.size >= MAX_LIVE_CONTEXTS) {
        const idle = [...live].filter((other) => !other.visible).sort((a, b) => a.lastSeen - b.lastSeen)[0];
        if (idle) {
            live.delete(idle);
            idle.releaseContext();
        }
    }
    live.add(holder);
}

export function liveContextCount(): number {
    return live.size;
}
