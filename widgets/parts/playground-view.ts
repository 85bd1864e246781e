// The playground's layout: the "Start from" row, the editor with the library beside the picture and
// its knobs (the reader's sliders, the camera, the renderer's stage switches and the cost view's key),
// the field check's verdict, the loops the budget cut, a note for what happened to the reader's code,
// and the figure's action row with the playground's own Copy link and its exports.
import type { FieldVerdict } from '../../lib/playground/field-check.ts';
import { LIBRARY_PREFIX } from '../../lib/playground/names.ts';
import { BUDGET_WORDS, cutLoopsNote } from '../../lib/playground/loops.ts';
import { type CodeEditor, mountCodeEditor } from './code-editor.ts';
import { element } from './figure.ts';
import type { FigureParts } from './figure.ts';
import { mountPalette } from './playground-palette.ts';
import { type Exportable, mountExports } from './playground-exports.ts';
import { StartMenu } from './playground-start.ts';
import { type StageSet, StageSwitches } from './stage-switches.ts';
import { CostLegend, EVALUATIONS_TOP } from './cost-legend.ts';

export type PlaygroundView = {
    editor: CodeEditor;
    starts: StartMenu;
    slidersBox: HTMLElement;
    cameraBox: HTMLElement;
    note(text: string): void;
    /** Says why the reader's code is not running, with a button to run it anyway. */
    blocked(text: string): void;
    clearNote(): void;
    /** Shows the field check's verdict; null clears it while a new program waits for its check. */
    showCheck(verdict: FieldVerdict | null): void;
    /** Names the lines of the reader's loops that the budget cut short; none clears it. */
    showCutLoops(lines: readonly number[]): void;
    /** Shows the stages on, and the cost view's key while the cost view is on. */
    showRenderer(stages: StageSet, costView: boolean, maxSteps: number): void;
};

export type ViewHandlers = {
    changed(source: string): void;
    /** An entry of "Start from" was chosen: its source is in the editor. */
    load(source: string): void;
    rerun(): void;
    share(button: HTMLButtonElement): void;
    stages(stages: StageSet): void;
    exports: Exportable;
};

/** What the reader's code may and must hold, under the editor. */
const CODE_HINT = `Your code defines float map(vec3 p), may define vec3 albedo(vec3 p) for its colours (the materials stage wears them) and may read u_time and u_resolution; main, fragColor, u_eye, u_target and names beginning ${LIBRARY_PREFIX} are the playground’s own. So that none runs for ever, ${BUDGET_WORDS}.`;

export function mountPlaygroundView(widget: { figure: HTMLElement; parts: FigureParts }, text: string, handlers: ViewHandlers): PlaygroundView {
    const { figure, parts } = widget;
    const toolbar = element('div', 'playground-toolbar');
    const work = element('div', 'playground-work');
    const codeColumn = element('div', 'playground-code');
    const pictureColumn = element('div', 'playground-picture');
    parts.stage.before(toolbar, work);
    work.append(codeColumn, pictureColumn);
    const editor = mountCodeEditor(codeColumn, {
        label: 'Your scene’s GLSL', value: text, hint: CODE_HINT,
        onChange: (source) => (starts.typed(source), handlers.changed(source)),
    });
    const starts = new StartMenu(toolbar, editor, handlers.load);
    mountPalette(codeColumn, (call) => editor.insertAtCursor(call));
    const slidersBox = element('div', 'playground-slider-box');
    const cameraBox = element('div', 'playground-camera');
    parts.knobs.append(slidersBox, cameraBox);
    const switches = new StageSwitches(parts.knobs, handlers.stages);
    const legend = new CostLegend(parts.knobs, 'map() evaluations per pixel, all stages together', EVALUATIONS_TOP);
    const check = element('p', 'playground-check');
    check.setAttribute('aria-live', 'polite');
    const cutLoops = element('p', 'playground-loops');
    cutLoops.setAttribute('aria-live', 'polite');
    const noteBox = element('div', 'playground-note');
    noteBox.setAttribute('aria-live', 'polite');
    noteBox.hidden = true;
    pictureColumn.append(parts.stage, parts.knobs, check, cutLoops, noteBox);

    // The base's Copy link writes the figure's knobs only; the playground's link carries its source.
    const row = figure.querySelector<HTMLElement>('.figure-actions')!;
    const baseCopy = row.querySelector('button')!;
    const copy = element('button', 'action-button', 'Copy link');
    copy.type = 'button';
    copy.title = 'Copy a link that holds your code, sliders and camera';
    copy.addEventListener('click', () => handlers.share(copy));
    baseCopy.replaceWith(copy);
    mountExports(row, row, handlers.exports);

    const say = (words: string, run: boolean) => {
        noteBox.hidden = false;
        noteBox.replaceChildren(element('p', '', words));
        if (!run) return;
        const again = element('button', 'action-button', 'Run my code anyway');
        again.type = 'button';
        again.addEventListener('click', () => {
            noteBox.hidden = true;
            handlers.rerun();
        });
        noteBox.append(again);
    };
    return {
        editor, starts, slidersBox, cameraBox,
        note: (words) => say(words, false),
        blocked: (words) => say(words, true),
        clearNote: () => (noteBox.hidden = true),
        showCheck(verdict) {
            check.textContent = verdict?.message ?? '';
            check.dataset.verdict = verdict?.kind ?? 'pending';
        },
        showCutLoops(lines) {
            cutLoops.textContent = cutLoopsNote(lines);
        },
        showRenderer(stages, costView, maxSteps) {
            switches.show(stages);
            legend.show(costView, maxSteps);
            legend.root.hidden = !costView;
        },
    };
}
