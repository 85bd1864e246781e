// Builds the inside of a widget figure around the author's <figcaption>: the stage (canvas and a
// message layer), the knob row and the code panel, in reading order.

export type FigureParts = {
    stage: HTMLElement;
    canvas: HTMLCanvasElement;
    knobs: HTMLElement;
    codePanel: HTMLDetailsElement;
    /** Shows a mapped compile error over the picture, or clears it with null. */
    showError(message: string | null): void;
    /** Replaces the picture with a note that WebGL2 is missing; the stage keeps its size. */
    showNoWebGL2(): void;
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
    const codePanel = element('details', 'code-panel');
    figure.querySelector('figcaption')?.after(stage, knobs, codePanel) ?? figure.append(stage, knobs, codePanel);

    return {
        stage,
        canvas,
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
        showNoWebGL2() {
            message.hidden = false;
            message.className = 'stage-message stage-note';
            message.replaceChildren(
                element('p', '', 'This figure is drawn live with WebGL2, which this browser did not provide.'),
                element('p', '', 'The text around it tells the same story.'),
            );
        },
    };
}

export function element<K extends keyof HTMLElementTagNameMap>(tag: K, className = '', text?: string): HTMLElementTagNameMap[K] {
    const node = document.createElement(tag);
    if (className) node.className = className;
    if (text !== undefined) node.textContent = text;
    return node;
}
