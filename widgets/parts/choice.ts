// A choice knob: a labelled group of radio buttons (arrow keys move between them), or a drop-down
// where the options are long, for a widget's choice fields such as which shape or which way to paint.
import { element } from './figure.ts';

export type ChoiceOption<T extends string> = { value: T; label: string };

export type Choice<T extends string> = { set(value: T): void };

let groups = 0;

export function addChoice<T extends string>(container: HTMLElement, legend: string, options: ChoiceOption<T>[], value: T, onChange: (value: T) => void): Choice<T> {
    const fieldset = element('fieldset', 'knob-choice');
    fieldset.append(element('legend', 'knob-label', legend));
    const name = `choice-${++groups}`;
    // The option checked as last set or picked by the reader: a widget sets every knob after any change, and each radio's write costs.
    let checked: T | null = null;
    const inputs = options.map((option) => {
        const label = element('label', 'knob-choice-option');
        const input = element('input');
        input.type = 'radio';
        input.name = name;
        input.value = option.value;
        input.addEventListener('change', () => {
            if (!input.checked) return;
            checked = option.value;
            onChange(option.value);
        });
        label.append(input, element('span', '', option.label));
        fieldset.append(label);
        return input;
    });
    container.append(fieldset);
    const set = (next: T) => {
        if (next === checked) return;
        checked = next;
        for (const input of inputs) input.checked = input.value === next;
    };
    set(value);
    return { set };
}

export function addSelect<T extends string>(container: HTMLElement, labelText: string, options: ChoiceOption<T>[], value: T, onChange: (value: T) => void): Choice<T> {
    const label = element('label', 'knob knob-select-row');
    const select = element('select', 'knob-select');
    for (const option of options) select.append(new Option(option.label, option.value));
    select.addEventListener('change', () => onChange(select.value as T));
    label.append(element('span', 'knob-label', labelText), select);
    container.append(label);
    const set = (next: T) => (select.value = next);
    set(value);
    return { set };
}
