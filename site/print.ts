// Levels on paper. Before printing, each figure's live picture becomes an <img> of what it shows
// at that moment (the picture with every layer over it, as Save PNG writes it), its knobs are written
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
    widget.snapshot((canvas) => pictures.push(canvas));
    const [picture] = pictures;
    if (!picture) return () => {};
    const still = document.createElement('img');
    still.className = 'print-still';
    still.alt = picture.getAttribute('aria-label') ?? '';
    still.src = picture.toDataURL('image/png');
    stage.after(still);
    return () => still.remove();
}

/** Opens or closes every `selector` box that is not so already; returns how to put each back. */
function setDetails(selector: string, open: boolean): () => void {
    const changed = [...document.querySelectorAll<HTMLDetailsElement>(selector)].filter((box) => box.open !== open);
    for (const box of changed) box.open = open;
    return () => changed.forEach((box) => (box.open = !open));
}
