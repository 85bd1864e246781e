// The reader's knobs: `uniform float NAME; // slider MIN MAX DEFAULT` lines become slider specs,
// and every other uniform, or a slider line that cannot be read, is reported with its line.

export type SliderSpec = { name: string; min: number; max: number; value: number; line: number };

/** Something in the reader's code that needs a word, at a 1-based line of it. */
export type LineIssue = { line: number; message: string };

/** Uniforms the playground sets itself: the reader uses them and declares none of them. */
export const FRAME_UNIFORMS = ['u_resolution', 'u_time', 'u_eye', 'u_target'];
export const MAX_SLIDERS = 12;

const UNIFORM = /^\s*uniform\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+([A-Za-z_]\w*)\s*;\s*(\/\/.*)?$/;
const ANNOTATION = /^\/\/\s*slider\b(.*)$/;

export function parseSliders(source: string): { sliders: SliderSpec[]; issues: LineIssue[] } {
    const sliders: SliderSpec[] = [];
    const issues: LineIssue[] = [];
    source.split(/\r\n?|\n/).forEach((text, index) => {
        const line = index + 1;
        const uniform = UNIFORM.exec(text);
        if (!uniform) {
            if (/^\s*uniform\b/.test(text)) issues.push({ line, message: 'write a uniform as `uniform float NAME; // slider MIN MAX DEFAULT`, one per line' });
            return;
        }
        const [, type, name, comment = ''] = uniform;
        if (FRAME_UNIFORMS.includes(name)) {
            issues.push({ line, message: `${name} is the playground's own uniform: use it without declaring it` });
            return;
        }
        if (type !== 'float') {
            issues.push({ line, message: `only float uniforms become sliders; ${name} is a ${type}` });
            return;
        }
        const annotation = ANNOTATION.exec(comment.trim());
        if (!annotation) {
            issues.push({ line, message: `${name} has no slider: add \`// slider MIN MAX DEFAULT\` after it, or it stays 0` });
            return;
        }
        const numbers = annotation[1].trim().split(/\s+/).filter((word) => word !== '');
        const [min, max, value] = numbers.map(Number);
        if (numbers.length !== 3 || ![min, max, value].every(Number.isFinite)) {
            issues.push({ line, message: `the slider for ${name} needs three numbers: MIN MAX DEFAULT` });
        } else if (!(min < max)) {
            issues.push({ line, message: `the slider for ${name} needs MIN below MAX, not ${min} and ${max}` });
        } else if (sliders.some((slider) => slider.name === name)) {
            issues.push({ line, message: `${name} already has a slider, on line ${sliders.find((s) => s.name === name)!.line}` });
        } else if (sliders.length === MAX_SLIDERS) {
            issues.push({ line, message: `at most ${MAX_SLIDERS} sliders; ${name} gets none and stays 0` });
        } else {
            sliders.push({ name, min, max, value: clampSlider({ min, max, value }, value), line });
        }
    });
    return { sliders, issues };
}

/** x kept within the slider's range; anything that is not a finite number gives its default. */
export function clampSlider(spec: { min: number; max: number; value: number }, x: unknown): number {
    const value = typeof x === 'number' && Number.isFinite(x) ? x : spec.value;
    return Math.min(Math.max(value, spec.min), spec.max);
}
