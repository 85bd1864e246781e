// The renderer's knobs beside its stage switches: the soft shadow's k and penumbra, the shadow
// march's steps and start offset (the two artefacts a reader can provoke), and the cost view.
import { type Choice, addChoice } from './choice.ts';
import { type Slider, addSlider, addToggle, formatFixed } from './knobs.ts';
import { RENDERER_SCHEMA, type RendererState } from './renderer-state.ts';
import { element } from './figure.ts';

type Patch = Partial<RendererState>;

export class ShadowKnobs {
    private readonly penumbra: Choice<'classic' | 'improved'>;
    private readonly sliders: Record<'k' | 'shadowSteps' | 'shadowOffset', Slider>;
    private readonly costToggle: HTMLInputElement;

    constructor(container: HTMLElement, state: RendererState, onChange: (patch: Patch) => void) {
        const row = element('div', 'shadow-knobs');
        container.append(row);
        this.sliders = {
            k: addSlider(row, {
                label: 'k', description: 'soft shadow hardness k', ...RENDERER_SCHEMA.k, step: 0.01, scale: 'log',
                value: state.k, format: formatFixed(1), onInput: (k) => onChange({ k }),
            }),
            shadowSteps: addSlider(row, {
                label: 'SHADOW_STEPS', description: 'steps of the shadow march', ...RENDERER_SCHEMA.shadowSteps, step: 1,
                value: state.shadowSteps, format: (n) => String(Math.round(n)), onInput: (shadowSteps) => onChange({ shadowSteps }),
            }),
            shadowOffset: addSlider(row, {
                label: 'start offset', description: 'shadow march start offset, in units of the hero’s offset 0.002·(1 + t)', ...RENDERER_SCHEMA.shadowOffset,
                step: 0.05, value: state.shadowOffset, format: (x) => `${x.toFixed(2)} ×`, onInput: (shadowOffset) => onChange({ shadowOffset }),
            }),
        };
        this.penumbra = addChoice(row, 'penumbra', [
            { value: 'classic', label: 'classic k·d/t' },
            { value: 'improved', label: 'improved' },
        ], state.penumbra, (penumbra) => onChange({ penumbra }));
        this.costToggle = addToggle(row, 'cost view (evaluations per pixel)', state.costView, (costView) => onChange({ costView }));
    }

    show(state: RendererState): void {
        this.sliders.k.set(state.k);
        this.sliders.shadowSteps.set(state.shadowSteps);
        this.sliders.shadowOffset.set(state.shadowOffset);
        this.penumbra.set(state.penumbra);
        this.costToggle.checked = state.costView;
    }
}
