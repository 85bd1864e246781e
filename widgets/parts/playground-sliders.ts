// The reader's sliders: one range control per annotated `uniform float` of their code. A slider
// that keeps its name and range keeps its value across a recompile; moving one only changes a
// uniform, so the picture follows without compiling anything.
import { type SliderSpec, clampSlider } from '../../lib/playground/sliders.ts';
import { element } from './figure.ts';
import { addSlider } from './knobs.ts';

/** Digits enough to tell the slider's steps apart. */
function digitsFor(spec: SliderSpec): number {
    return Math.min(6, Math.max(0, Math.ceil(-Math.log10((spec.max - spec.min) / 200))));
}

export class ReaderSliders {
    readonly root = element('div', 'playground-sliders');
    private specs: SliderSpec[] = [];
    private values: Record<string, number> = {};

    constructor(parent: HTMLElement, private readonly changed: () => void) {
        this.root.setAttribute('role', 'group');
        this.root.setAttribute('aria-label', 'your sliders');
        parent.append(this.root);
    }

    /** The uniforms' values by name, each within its slider's range. */
    get uniforms(): Record<string, number> {
        return { ...this.values };
    }

    /** Shows the sliders of a program that compiled; `start` gives values to take where a name matches (a link's). */
    show(specs: SliderSpec[], start: Record<string, number> = {}): void {
        const same = (a: SliderSpec, b: SliderSpec) => a.name === b.name && a.min === b.min && a.max === b.max;
        const kept = Object.keys(start).length === 0 && specs.length === this.specs.length && specs.every((spec, i) => same(spec, this.specs[i]));
        if (kept) return;
        const old = this.values;
        this.specs = specs;
        this.values = Object.fromEntries(specs.map((spec) => [spec.name, clampSlider(spec, start[spec.name] ?? old[spec.name] ?? spec.value)]));
        this.root.replaceChildren();
        this.root.hidden = specs.length === 0;
        const digits = new Map(specs.map((spec) => [spec.name, digitsFor(spec)]));
        for (const spec of specs) {
            addSlider(this.root, {
                label: spec.name, description: `${spec.name}, your slider from line ${spec.line}`,
                min: spec.min, max: spec.max, step: (spec.max - spec.min) / 200, value: this.values[spec.name],
                format: (x) => x.toFixed(digits.get(spec.name)),
                onInput: (x) => {
                    this.values[spec.name] = clampSlider(spec, x);
                    this.changed();
                },
            });
        }
    }
}
