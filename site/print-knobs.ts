// A knob row as words for paper: each labelled control with the value it holds now, e.g.
// "MAX_STEPS = 128 · ε = 1.0e-3 · step-cost view: off · field: exact". Print hides the controls.

function labelOf(control: HTMLInputElement | HTMLSelectElement): string {
    const label = control.labels?.[0]?.textContent ?? control.getAttribute('aria-label') ?? '';
    return label.replace(/\s+/g, ' ').trim();
}

/** The settings of every form control under `knobs`, in reading order. */
export function describeKnobs(knobs: Element): string[] {
    const settings: string[] = [];
    for (const control of knobs.querySelectorAll<HTMLInputElement | HTMLSelectElement>('input, select')) {
        if (control instanceof HTMLSelectElement) {
            settings.push(`${labelOf(control).replace(control.textContent ?? '', '').trim()}: ${control.selectedOptions[0]?.textContent ?? ''}`);
        } else if (control.type === 'checkbox') {
            settings.push(`${labelOf(control)}: ${control.checked ? 'on' : 'off'}`);
        } else if (control.type === 'radio') {
            const legend = control.closest('fieldset')?.querySelector('legend')?.textContent ?? control.name;
            if (control.checked) settings.push(`${legend}: ${labelOf(control)}`);
        } else {
            // A slider's label already reads "symbol = value".
            settings.push(labelOf(control));
        }
    }
    return settings.filter((setting) => setting !== '');
}

/** Puts the settings of `knobs` as a line of text after it; returns how to take the line away. */
export function writeKnobsOut(knobs: Element): () => void {
    const settings = describeKnobs(knobs);
    if (settings.length === 0) return () => {};
    const line = document.createElement('p');
    line.className = 'print-knobs';
    line.textContent = `Set to: ${settings.join(' · ')}`;
    knobs.before(line);
    return () => line.remove();
}
