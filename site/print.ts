// Levels on paper. Before printing, each figure's live picture becomes an <img> of what it shows
// at that moment (every visible canvas of its stage, stacked in order), its knobs are written
// out as text, and the go-deeper boxes open while the code panels close; after printing all of
// it is put back. styles/print.css hides the controls and lays the pages out.
import { writeKnobsOut } from './print-knobs.ts';

type Snapshotting = { snapshot(use: (canvas: HTMLCanvasElement) => void): void };

export type PrintHooks = {
    /** Turns the page into its paper form; beforeprint calls it, and so may a test or a PDF tool. */
    preparePrint(): void;
    /** Gives the live page back; afterprint calls it. */
    finishPrint(): void;
};

export function printable(widgets: ReadonlyMap<HTMLElement, Snapshotting>): PrintHooks {
    let undo: (() => void)[] | null = null;
    const hooks: PrintHooks = {
        preparePrint() {
            if (undo) return;
            undo = [...widgets].map(([figure, widget]) => showStill(figure, widget));
            for (const knobs of document.querySelectorAll('.knobs')) undo.push(writeKnobsOut(knobs));
            undo.push(setDetails('details.deeper', true), setDetails('details.code-panel', false));
        },
        finishPrint() {
            undo?.forEach((restore) => restore());
            undo = null;
        },
    };
    addEventListener('beforeprint', hooks.preparePrint);
    addEventListener('afterprint', hooks.finishPrint);
    // Print preview and PDF tools that only switch the media type fire no beforeprint, but do this.
    matchMedia('print').addEventListener('change', (event) => (event.matches ? hooks.preparePrint() : hooks.finishPrint()));
    return hooks;
}

/** Puts the figure's picture as drawn now after its stage, as an image print shows in its place. */
function showStill(figure: HTMLElement, widget: Snapshotting): () => void {
    const stage = figure.querySelector<HTMLElement>('.stage');
    if (!stage) return () => {};
    const pictures: HTMLCanvasElement[] = [];
    // A widget that composites its own layers (the stepper) hands back a canvas of its own, already whole.
    widget.snapshot((canvas) => pictures.push(canvas.isConnected ? stackLayers(stage, canvas) : canvas));
    const [picture] = pictures;
    if (!picture) return () => {};
    const still = document.createElement('img');
    still.className = 'print-still';
    still.alt = picture.getAttribute('aria-label') ?? '';
    still.src = picture.toDataURL('image/png');
    stage.after(still);
    return () => still.remove();
}

/** One canvas holding every visible canvas of the stage where it sits over `base`, at the finest resolution among them. */
function stackLayers(stage: HTMLElement, base: HTMLCanvasElement): HTMLCanvasElement {
    const frame = base.getBoundingClientRect();
    const layers = [...stage.querySelectorAll('canvas')].filter((layer) => layer.checkVisibility() && layer.clientWidth > 0);
    const scale = Math.max(1, ...layers.map((layer) => layer.width / layer.clientWidth));
    const out = document.createElement('canvas');
    out.width = Math.max(1, Math.round(frame.width * scale));
    out.height = Math.max(1, Math.round(frame.height * scale));
    out.setAttribute('aria-label', base.getAttribute('aria-label') ?? '');
    const context = out.getContext('2d');
    for (const layer of layers) {
        const box = layer.getBoundingClientRect();
        context?.drawImage(layer, (box.left - frame.left) * scale, (box.top - frame.top) * scale, box.width * scale, box.height * scale);
    }
    return out;
}

/** Opens or closes every `selector` box that is not so already; returns how to put each back. */
function setDetails(selector: string, open: boolean): () => void {
    const changed = [...document.querySelectorAll<HTMLDetailsElement>(selector)].filter((box) => box.open !== open);
    for (const box of changed) box.open = open;
    return () => changed.forEach((box) => (box.open = !open));
}
