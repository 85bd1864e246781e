// The renderer's stage switches: one labelled checkbox per stage in the order they are flipped,
// with "next stage" and "all / none" buttons. Switching a stage on switches on what it needs;
// switching it off leaves the stages that need it as the reader set them, marked as waiting for it
// (lib/render/stages.ts), so switching it on again brings them back.
import { STAGES, type Stage, waitsFor, withNeeds } from '../../lib/render/stages.ts';
import { addButton } from './knobs.ts';
import { element, showText } from './figure.ts';

export const STAGE_LABELS: Record<Stage, string> = {
    normals: 'normals as colour',
    lambert: 'Lambert light',
    hardShadow: 'hard shadow',
    softShadow: 'soft shadow',
    occlusion: 'ambient occlusion',
    materials: 'materials',
    reflection: 'one-bounce reflection',
    skyFog: 'sky and fog',
    toneMap: 'tone map',
};

export type StageSet = Record<Stage, boolean>;

type Switch = { input: HTMLInputElement; item: HTMLElement; note: HTMLElement };

export class StageSwitches {
    private readonly switches = new Map<Stage, Switch>();
    private readonly next: HTMLButtonElement;

    constructor(container: HTMLElement, private readonly onChange: (stages: StageSet) => void) {
        const fieldset = element('fieldset', 'stage-switches');
        fieldset.append(element('legend', 'knob-label', 'stages (silhouette always on)'));
        const list = element('ol', 'stage-list');
        for (const stage of STAGES) {
            const label = element('label', 'stage-switch');
            const input = element('input');
            input.type = 'checkbox';
            input.addEventListener('change', () => this.flip(stage, input.checked));
            const note = element('span', 'stage-waits'); // inside the label, so the checkbox's name says it waits
            label.append(input, element('span', '', STAGE_LABELS[stage]), note);
            const item = element('li');
            item.append(label);
            list.append(item);
            this.switches.set(stage, { input, item, note });
        }
        const buttons = element('div', 'stage-buttons');
        this.next = addButton(buttons, 'Next stage ▸', () => {
            const stage = STAGES.find((s) => !this.switches.get(s)!.input.checked);
            if (stage) this.flip(stage, true);
        });
        addButton(buttons, 'All', () => this.emit(new Set(STAGES)));
        addButton(buttons, 'None', () => this.emit(new Set()));
        fieldset.append(list, buttons);
        container.append(fieldset);
    }

    show(stages: StageSet): void {
        const on = new Set(STAGES.filter((stage) => stages[stage]));
        for (const [stage, { input, item, note }] of this.switches) {
            input.checked = on.has(stage);
            const waiting = on.has(stage) ? waitsFor(stage, on) : null;
            item.classList.toggle('waiting', waiting !== null);
            showText(note, waiting ? ` (waits for ${STAGE_LABELS[waiting]})` : '');
        }
        this.next.disabled = STAGES.every((stage) => stages[stage]);
    }

    private flip(stage: Stage, on: boolean): void {
        const current = new Set(STAGES.filter((s) => this.switches.get(s)!.input.checked && s !== stage));
        this.emit(on ? withNeeds([...current, stage]) : current);
    }

    private emit(on: ReadonlySet<Stage>): void {
        this.onChange(Object.fromEntries(STAGES.map((stage) => [stage, on.has(stage)])) as StageSet);
    }
}
