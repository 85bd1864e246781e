// One call binds a knob to a field of a widget's state: the control (slider, toggle, radio group
// or drop-down) takes its label, range, step, scale and format from the schema field, writes
// through the widget's set() and shows the state again after every change: the controls at once
// (a key pressed next steps from there), a slider's label with the widget's readouts.
import type { BooleanField, ChoiceField, Field, NumberField, Schema, StateOf } from '../../lib/state.ts';
import { type Slider, addSlider, addToggle } from './knobs.ts';
import { type Choice, addChoice, addSelect } from './choice.ts';

/** The keys of a schema whose fields are of kind F. */
export type KeysOf<S extends Schema, F extends Field> = { [K in keyof S]: S[K] extends F ? K : never }[keyof S] & string;

export type Bindable<S extends Schema> = {
    readonly schema: S;
    readonly state: StateOf<S>;
    set(patch: Record<string, unknown>): void;
};

export class Controls<S extends Schema> {
    private readonly places: (() => void)[] = [];
    private readonly labels: (() => void)[] = [];

    constructor(private readonly widget: Bindable<S>) {}

    slider(key: KeysOf<S, NumberField>, container: HTMLElement): Slider {
        const field = this.field(key) as NumberField;
        const slider = addSlider(container, {
            label: field.label ?? key, description: field.description ?? field.label ?? key,
            min: field.min, max: field.max, step: field.step ?? (field.integer ? 1 : 0.01), scale: field.scale ?? 'linear',
            value: this.value(key) as number, format: field.format ?? String,
            onInput: (value) => this.widget.set({ [key]: value }), labelledByOwner: true,
        });
        this.places.push(() => slider.moveTo(this.value(key) as number));
        this.labels.push(() => slider.showValue(this.value(key) as number));
        return slider;
    }

    toggle(key: KeysOf<S, BooleanField>, container: HTMLElement): HTMLInputElement {
        const input = addToggle(container, this.field(key).label ?? key, this.value(key) as boolean, (on) => this.widget.set({ [key]: on }));
        this.places.push(() => (input.checked = this.value(key) as boolean));
        return input;
    }

    /** Radio buttons, or a drop-down (`select`) where the option labels are long. */
    choice(key: KeysOf<S, ChoiceField>, container: HTMLElement, kind: 'radio' | 'select' = 'radio'): Choice<string> {
        const field = this.field(key) as ChoiceField;
        const options = field.options.map((value) => ({ value, label: field.optionLabels?.[value] ?? value }));
        const add = kind === 'radio' ? addChoice : addSelect;
        const choice = add(container, field.label ?? key, options, this.value(key) as string, (value) => this.widget.set({ [key]: value }));
        this.places.push(() => choice.set(this.value(key) as string));
        return choice;
    }

    /** Every bound control is set to the state as it is now. */
    place(): void {
        for (const place of this.places) place();
    }

    /** Every bound slider's label shows the state's value. */
    showLabels(): void {
        for (const label of this.labels) label();
    }

    private field(key: string): Field {
        return this.widget.schema[key];
    }

    private value(key: string): unknown {
        return (this.widget.state as Record<string, unknown>)[key];
    }
}
