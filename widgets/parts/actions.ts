// The row under a figure's knobs: "Copy link" (a permalink to the widget's state, e.g.
// #field-slicer?sliceZ=0.3) and "Save PNG" (the picture as drawn now).
import { type Schema, type StateOf, decodeState, encodeState } from '../../lib/state.ts';
import { element } from './figure.ts';

type Shareable<S extends Schema> = {
    figure: HTMLElement;
    schema: S;
    state: StateOf<S>;
    /** The state as the reader sees it now, where it runs ahead of `state` (an animation playing). */
    shownState?(): StateOf<S>;
    parts: { knobs: HTMLElement };
    snapshot(use: (canvas: HTMLCanvasElement) => void): void;
};

/** The state a permalink gives this figure: only the first figure of its kind on the page is addressed. */
export function readPermalink<S extends Schema>(figure: HTMLElement, schema: S): Partial<StateOf<S>> {
    const name = figure.dataset.widget ?? '';
    const hash = decodeHash(location.hash);
    const [target, query = ''] = hash.split('?');
    if (target !== name || document.querySelector(`figure[data-widget="${name}"]`) !== figure) return {};
    return decodeState(schema, query);
}

export function permalink<S extends Schema>(widget: Shareable<S>): string {
    const query = encodeState(widget.schema, widget.shownState?.() ?? widget.state);
    const url = new URL(location.href);
    url.hash = `${widget.figure.dataset.widget}${query ? `?${query}` : ''}`;
    return url.href;
}

export function addFigureActions<S extends Schema>(widget: Shareable<S>): void {
    const row = element('div', 'figure-actions');
    const copy = element('button', 'action-button', 'Copy link');
    copy.type = 'button';
    copy.title = 'Copy a link to this figure as it is set now';
    copy.addEventListener('click', async () => {
        const url = permalink(widget);
        history.replaceState(null, '', url);
        copy.textContent = await navigator.clipboard.writeText(url).then(() => 'Link copied', () => 'Link is in the address bar');
        setTimeout(() => (copy.textContent = 'Copy link'), 1500);
    });
    const save = element('button', 'action-button', 'Save PNG');
    save.type = 'button';
    save.title = 'Save the picture as a PNG file';
    save.addEventListener('click', () =>
        widget.snapshot((canvas) => canvas.toBlob((blob) => {
            if (!blob) return;
            const link = element('a');
            link.href = URL.createObjectURL(blob);
            link.download = `${widget.figure.dataset.widget}.png`;
            link.click();
            setTimeout(() => URL.revokeObjectURL(link.href), 1000);
        }, 'image/png')),
    );
    row.append(copy, save);
    widget.parts.knobs.after(row);
}

function decodeHash(hash: string): string {
    try {
        return decodeURIComponent(hash.replace(/^#/, ''));
    } catch {
        return '';
    }
}
