// The renderer's stage switches: one labelled checkbox per stage in the order they are flipped,
// with "next stage" and "all / none" buttons. Switching a stage on switches on what it needs;
// switching it off switches off what needs it (lib/render/stages.ts).
import { STAGES, type Stage, dependants, withNeeds } from '../../lib/render/stages.ts';
import { addButton } from './knobs.ts';
import { element } from './figure.ts';

export const STAGE_LABELS: Record<Stage, string> = {
    normals: 'normals as colour',
    lambert: 'Lambert light',
    hardShadow: 'hard shadow',
    softShadow: 'soft shadow',
    occlusion: 'ambient occlusion',
    materials: 'materials',
    reflection: 'one-bounce reflection',
    skyFog: 'sky and fog',
    gamma: 'tone map and gamma',
};

export type StageSet = Record<Stage, boolean>;

export class StageSwitches {
    private readonly inputs = new Map<Stage, HTMLInputElement>();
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
            label.append(input, element('span', '', STAGE_LABELS[stage]));
            const item = element('li');
            item.append(label);
            list.append(item);
            this.inputs.set(stage, input);
        }
        const buttons = element('div', 'stage-buttons');
        this.next = addButton(buttons, 'Next stage ▸', () => {
            const stage = STAGES.find((s) => !this.inputs.get(s)!.checked);
            if (stage) this.flip(stage, true);
        });
        addButton(buttons, 'All', () => this.emit(new Set(STAGES)));
        addButton(buttons, 'None', () => this.emit(new Set()));
        fieldset.append(list, buttons);
        container.append(fieldset);
    }

    show(stages: StageSet): void {
        for (const [stage, input] of this.inputs) input.checked = stages[stage];
        this.next.disabled = STAGES.every((stage) => stages[stage]);
    }

    private flip(stage: Stage, on: boolean): void {
        const current = new Set(STAGES.filter((s) => this.inputs.get(s)!.checked && s !== stage));
        if (on) this.emit(withNeeds([...current, stage]));
        else this.emit(new Set([...current].filter((s) => !dependants(stage).includes(s))));
    }

    private emit(on: ReadonlySet<Stage>): void {
        this.onChange(Object.fromEntries(STAGES.map((stage) => [stage, on.has(stage)])) as StageSet);
    }
}
