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

/** The settings a permalink in the address gives this figure, or null when it names another: only the first figure of its kind on the page is addressed. */
function linkedSettings(figure: HTMLElement): string | null {
    const name = figure.dataset.widget ?? '';
    const [target, query = ''] = decodeHash(location.hash).split('?');
    return target === name && document.querySelector(`figure[data-widget="${name}"]`) === figure ? query : null;
}

/** The state a permalink gives this figure. */
export function readPermalink<S extends Schema>(figure: HTMLElement, schema: S): Partial<StateOf<S>> {
    const query = linkedSettings(figure);
    return query === null ? {} : decodeState(schema, query);
}

/** A link with settings names no element's id (`#renderer?normals=1`), so the browser scrolls nowhere: the figure it addresses is scrolled into view as a bare `#renderer` is. */
export function showLinkedFigure(figure: HTMLElement): void {
    if (linkedSettings(figure)) figure.scrollIntoView({ block: 'start' });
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
