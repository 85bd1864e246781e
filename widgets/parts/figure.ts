// Builds the inside of a widget figure around the author's <figcaption>: the stage (canvas and a
// message layer), the knob row and the code panel, in reading order.

export type FigureParts = {
    stage: HTMLElement;
    canvas: HTMLCanvasElement;
    knobs: HTMLElement;
    codePanel: HTMLDetailsElement;
    /** Shows a mapped compile error over the picture, or clears it with null. */
    showError(message: string | null): void;
    /** Says that WebGL2 is missing: over the whole stage, or as a strip under a fallback picture. */
    showNoWebGL2(underPicture?: boolean): void;
    /** Swaps the WebGL canvas for a 2D one of the same size, for a picture drawn by the twin. */
    replaceWithCanvas2D(): CanvasRenderingContext2D | null;
};

export function mountFigure(figure: HTMLElement): FigureParts {
    const stage = element('div', 'stage');
    const canvas = element('canvas', 'stage-canvas');
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', figure.querySelector('figcaption strong')?.textContent ?? 'interactive figure');
    const message = element('div', 'stage-message');
    message.hidden = true;
    stage.append(canvas, message);

    const knobs = element('div', 'knobs');
    const parts = { canvas };
    const codePanel = element('details', 'code-panel');
    figure.querySelector('figcaption')?.after(stage, knobs, codePanel) ?? figure.append(stage, knobs, codePanel);

    return {
        stage,
        get canvas() {
            return parts.canvas;
        },
        knobs,
        codePanel,
        showError(text) {
            message.hidden = text === null;
            message.className = 'stage-message stage-error';
            message.replaceChildren();
            if (text !== null) {
                message.append(element('strong', '', 'This shader did not compile.'), element('pre', '', text));
            }
        },
        showNoWebGL2(underPicture = false) {
            message.hidden = false;
            message.className = underPicture ? 'stage-message stage-note stage-note-strip' : 'stage-message stage-note';
            message.replaceChildren(
                element('p', '', underPicture
                    ? 'A still picture computed on the CPU: this browser did not provide WebGL2 for the live figure.'
                    : 'This figure is drawn live with WebGL2, which this browser did not provide.'),
                ...(underPicture ? [] : [element('p', '', 'The text around it tells the same story.')]),
            );
        },
        replaceWithCanvas2D() {
            const replacement = element('canvas', 'stage-canvas');
            for (const name of ['role', 'aria-label']) replacement.setAttribute(name, parts.canvas.getAttribute(name) ?? '');
            parts.canvas.replaceWith(replacement);
            parts.canvas = replacement;
            return replacement.getContext('2d');
        },
    };
}

export function element<K extends keyof HTMLElementTagNameMap>(tag: K, className = '', text?: string): HTMLElementTagNameMap[K] {
    const node = document.createElement(tag);
    if (className) node.className = className;
    if (text !== undefined) node.textContent = text;
    return node;
}

/**
 * Writes a readout's text only when it changed (the same text written again still costs the page a style
 * and layout pass), into its one text node where it has one: about half the cost of a new node. True when it wrote.
 */
export function showText(node: HTMLElement, text: string): boolean {
    const only = node.firstChild;
    if (only instanceof Text && only === node.lastChild) {
        if (only.data === text) return false;
        only.data = text;
    } else {
        if (node.textContent === text) return false;
        node.textContent = text;
    }
    return true;
}
