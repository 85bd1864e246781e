// Knobs under a picture: real, labelled form controls that show their symbol and value
// (`ε = 1.0e-3`) in monospace digits. Every value is clamped to the knob's range, so a knob can
// never hand a widget something unsafe.
import { clamp } from '../../lib/state.ts';
import { element, showText } from './figure.ts';

export type SliderSpec = {
    /** What the label shows before the value: a symbol or name, e.g. `ε` or `MAX_STEPS`. */
    label: string;
    /** Spoken description for screen readers, e.g. "surface epsilon". */
    description: string;
    min: number;
    max: number;
    /** Step in value units; in log scale, the step of log10(value). */
    step: number;
    value: number;
    scale?: 'linear' | 'log';
    format: (value: number) => string;
    onInput: (value: number) => void;
    /** Set where onInput shows the value back (a widget's bound knob, whose label follows in its frame): the input alone leaves the label alone. */
    labelledByOwner?: boolean;
};

/** set() moves the thumb and shows the value; moveTo() only moves the thumb and showValue() only writes the label. */
export type Slider = { input: HTMLInputElement; set(value: number): void; moveTo(value: number): void; showValue(value: number): void };

export function addSlider(container: HTMLElement, spec: SliderSpec): Slider {
    const log = spec.scale === 'log';
    const toInput = (v: number) => (log ? Math.log10(v) : v);
    // A log range is cut into whole steps of about spec.step, so its last step lands on log10(max) and the thumb reaches max.
    const span = toInput(spec.max) - toInput(spec.min);
    const step = log ? span / Math.max(1, Math.round(span / spec.step)) : spec.step;
    // Either end of the range is its value exactly, not 10 to a power rounded on the way.
    const fromInput = (x: number) => {
        if (log && Math.abs(x - toInput(spec.max)) < step / 2) return spec.max;
        if (log && Math.abs(x - toInput(spec.min)) < step / 2) return spec.min;
        return clamp(log ? 10 ** x : x, spec.min, spec.max);
    };

    const label = element('label', 'knob');
    const text = element('span', 'knob-label');
    const input = element('input');
    input.type = 'range';
    input.min = String(toInput(spec.min));
    input.max = String(toInput(spec.max));
    input.step = String(step);
    input.setAttribute('aria-label', spec.description);
    label.append(text, input);
    container.append(label);

    // Every knob shows the state again after any change: only what differs is written, so a knob
    // that did not move leaves the page's layout alone.
    const showValue = (value: number) => {
        const shown = `${spec.label} = ${spec.format(clamp(value, spec.min, spec.max))}`;
        if (showText(text, shown)) input.setAttribute('aria-valuetext', shown);
    };
    // The thumb's value as last written or moved by the reader (every move fires an input event): writing
    // even the same value costs about 50 µs and reading it 10, for each knob after every change.
    let placed = '';
    const moveTo = (value: number) => {
        const shown = String(toInput(clamp(value, spec.min, spec.max)));
        if (placed === shown) return;
        input.value = shown;
        placed = input.value; // as the range's step rounded it
    };
    const set = (value: number) => {
        moveTo(value);
        showValue(value);
    };
    input.addEventListener('input', () => {
        placed = input.value;
        const value = fromInput(Number(placed));
        if (!spec.labelledByOwner) showValue(value);
        spec.onInput(value);
    });
    set(spec.value);
    return { input, set, moveTo, showValue };
}

export function addToggle(container: HTMLElement, labelText: string, checked: boolean, onChange: (on: boolean) => void): HTMLInputElement {
    const label = element('label', 'knob knob-toggle');
    const input = element('input');
    input.type = 'checkbox';
    input.checked = checked;
    input.addEventListener('change', () => onChange(input.checked));
    label.append(input, element('span', 'knob-label', labelText));
    container.append(label);
    return input;
}

export function addButton(container: HTMLElement, text: string, onClick: () => void): HTMLButtonElement {
    const button = element('button', 'knob-button', text);
    button.type = 'button';
    button.addEventListener('click', onClick);
    container.append(button);
    return button;
}

/** A live readout beside the knobs, e.g. the slice's radius. */
export function addReadout(container: HTMLElement, description: string): HTMLOutputElement {
    const output = element('output', 'readout');
    output.setAttribute('aria-label', description);
    container.append(output);
    return output;
}
