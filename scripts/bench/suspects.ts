// In-page code of the benchmark (each function self-contained, for page.evaluate) that takes a
// widget's frame apart: the suspects of a slow frame, each timed alone, and a switch that leaves
// out a widget's 2D overlay (the stepper's circles and dots), or redraws it every frame, so its share of the frame shows.
type SuspectWindow = Window & {
    benchKnob?: { figure: HTMLElement };
    benchPress?: () => void;
    /** Each overlay's own draw method, kept the first time its mode is set: a page holds several widgets with overlays. */
    benchOverlayDraws?: WeakMap<object, (...args: unknown[]) => void>;
};

/**
 * Reading the canvas's clientWidth right after the knob's handler changed the readouts (a forced
 * style and layout) against reading it again (clean), and the frame's program lookup (find the
 * program for the current defines in the cache, bind it), over `count` knob moves.
 */
export function timeSuspects(count: number): Promise<{ readoutLayoutMs: number[]; cleanReadMs: number[]; lookupMs: number[] }> {
    const w = window as SuspectWindow;
    const figure = w.benchKnob!.figure;
    const canvas = figure.querySelector('canvas')!;
    const gl = canvas.getContext('webgl2')!;
    // programSpec and useProgram are the frame's own (protected and private in TypeScript).
    const widget = window.signedDistance.widgets.get(figure) as unknown as { programSpec(): unknown; useProgram(gl: WebGL2RenderingContext, spec: unknown, shownInPanel: boolean): void };
    const result = { readoutLayoutMs: [] as number[], cleanReadMs: [] as number[], lookupMs: [] as number[] };
    return new Promise((resolve) => {
        const next = () => requestAnimationFrame(() => {
            w.benchPress!();
            const a = performance.now();
            void canvas.clientWidth;
            const b = performance.now();
            void canvas.clientWidth;
            const c = performance.now();
            widget.useProgram(gl, widget.programSpec(), false);
            const d = performance.now();
            result.readoutLayoutMs.push(b - a);
            result.cleanReadMs.push(c - b);
            result.lookupMs.push(d - c);
            if (result.lookupMs.length < count) requestAnimationFrame(next); else requestAnimationFrame(() => resolve(result));
        });
        next();
    });
}

export type OverlayMode = 'as-drawn' | 'left-out' | 'every-frame';

/**
 * Sets how the widget's 2D overlay is drawn: as the widget draws it (only when what it shows
 * changed), left out, or redrawn in every frame as a drag redraws it (what it last drew forgotten
 * first). False when the widget has none.
 */
export function setOverlayMode(mode: OverlayMode): boolean {
    const w = window as SuspectWindow;
    const figure = w.benchKnob!.figure;
    const canvas = figure.querySelector('canvas');
    // The overlay is the widget's part with a canvas of its own and a draw method, `shown` what it
    // last drew (a private field in TypeScript). The look-at camera's outside view paints in full whenever it is drawn.
    const widget = window.signedDistance.widgets.get(figure) as unknown as Record<string, unknown>;
    const overlay = Object.values(widget).find((part): part is { canvas: HTMLCanvasElement; draw: (...args: unknown[]) => void; shown?: unknown } => {
        const candidate = part as { canvas?: unknown; draw?: unknown } | null;
        return typeof candidate === 'object' && candidate !== null && candidate.canvas instanceof HTMLCanvasElement && candidate.canvas !== canvas && typeof candidate.draw === 'function';
    });
    if (!overlay) return false;
    const originals = (w.benchOverlayDraws ??= new WeakMap());
    if (!originals.has(overlay)) originals.set(overlay, overlay.draw);
    const draw = originals.get(overlay)!;
    overlay.draw = mode === 'as-drawn' ? draw : mode === 'left-out' ? () => undefined : (...args: unknown[]) => {
        if ('shown' in overlay) overlay.shown = [];
        draw.apply(overlay, args);
    };
    return true;
}
