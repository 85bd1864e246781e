// The three knobs of raymarch() as sliders, for widgets whose reader may turn them: MAX_STEPS,
// the surface epsilon (log scale, wide enough to show an inflated surface and banding) and the far limit.
import type { MarchOptions } from '../../lib/march.ts';
import type { Schema } from '../../lib/state.ts';
import { type Slider, addSlider, formatExponent, formatFixed } from './knobs.ts';
import { MARCH_LIMITS } from './march-knobs.ts';
import { STEPPER } from '../../lib/scenes/sphere-stepper.ts';

// Both Level 3 showpieces march the same scene, so they start from the same knobs.
export const MARCH_SCHEMA = {
    maxSteps: { kind: 'number', min: 1, max: 256, default: STEPPER.march.maxSteps, integer: true },
    epsilon: { kind: 'number', min: 1e-5, max: MARCH_LIMITS.epsilon[1], default: STEPPER.march.epsilon },
    far: { kind: 'number', min: 1, max: 20, default: STEPPER.march.far },
} satisfies Schema;

export type MarchState = { maxSteps: number; epsilon: number; far: number };

export type MarchSliders = { show(state: MarchState): void; sliders: Slider[] };

export function marchOptionsOf(state: MarchState): MarchOptions {
    return { maxSteps: state.maxSteps, epsilon: state.epsilon, far: state.far };
}

export function addMarchSliders(container: HTMLElement, state: MarchState, onInput: (patch: Partial<MarchState>) => void): MarchSliders {
    const steps = addSlider(container, {
        label: 'MAX_STEPS', description: 'most evaluations of the field per ray',
        ...MARCH_SCHEMA.maxSteps, step: 1, value: state.maxSteps, format: (x) => String(Math.round(x)),
        onInput: (maxSteps) => onInput({ maxSteps: Math.round(maxSteps) }),
    });
    const epsilon = addSlider(container, {
        label: 'ε', description: 'surface epsilon, relative to t',
        ...MARCH_SCHEMA.epsilon, step: 0.05, scale: 'log', value: state.epsilon, format: formatExponent,
        onInput: (value) => onInput({ epsilon: value }),
    });
    const far = addSlider(container, {
        label: 'far', description: 'far limit: a ray whose t passes it is a miss',
        ...MARCH_SCHEMA.far, step: 0.1, value: state.far, format: formatFixed(1),
        onInput: (value) => onInput({ far: value }),
    });
    return {
        sliders: [steps, epsilon, far],
        show(state) {
            steps.set(state.maxSteps);
            epsilon.set(state.epsilon);
            far.set(state.far);
        },
    };
}
