// The three knobs of raymarch() in one table: the ranges a define may take (MAX_STEPS,
// SURFACE_EPSILON, FAR_LIMIT) and the fields a reader turns, with their controls; a scene gives the defaults.
import { type Defines, glslFloat, glslInt } from './glsl/compose.ts';
import type { MarchOptions } from './march.ts';
import { type Schema, clamp } from './state.ts';
import { formatExponent, formatFixed, formatInteger } from './format.ts';

/** What the GLSL loop may be given at all, whoever asks. */
export const MARCH_LIMITS = {
    maxSteps: [0, 1024],
    epsilon: [0, 0.1],
    far: [0.1, 1e6],
} as const;

export function clampMarch(options: MarchOptions): MarchOptions {
    return {
        maxSteps: Math.round(clamp(options.maxSteps, ...MARCH_LIMITS.maxSteps)),
        epsilon: clamp(options.epsilon, ...MARCH_LIMITS.epsilon),
        far: clamp(options.far, ...MARCH_LIMITS.far),
    };
}

export function marchDefines(options: MarchOptions): Defines {
    const safe = clampMarch(options);
    return {
        MAX_STEPS: glslInt(safe.maxSteps),
        SURFACE_EPSILON: glslFloat(safe.epsilon),
        FAR_LIMIT: glslFloat(safe.far),
    };
}

/**
 * The knobs as a reader turns them, starting from a scene's defaults: MAX_STEPS, the surface
 * epsilon (log scale, wide enough to show an inflated surface and banding) and the far limit.
 */
export function marchSchema(defaults: MarchOptions) {
    return {
        maxSteps: {
            kind: 'number', min: 1, max: 256, default: defaults.maxSteps, integer: true,
            label: 'MAX_STEPS', description: 'most evaluations of the field per ray', step: 1, format: formatInteger,
        },
        epsilon: {
            kind: 'number', min: 1e-5, max: MARCH_LIMITS.epsilon[1], default: defaults.epsilon,
            label: 'ε', description: 'surface epsilon, relative to t', step: 0.05, scale: 'log', format: formatExponent,
        },
        far: {
            kind: 'number', min: 1, max: 20, default: defaults.far,
            label: 'far', description: 'far limit: a ray whose t passes it is a miss', step: 0.1, format: formatFixed(1),
        },
    } as const satisfies Schema;
}

/** The knobs in the order their sliders stand. */
export const MARCH_KEYS = ['maxSteps', 'epsilon', 'far'] as const;

export type MarchState = { maxSteps: number; epsilon: number; far: number };

export function marchOptionsOf(state: MarchState): MarchOptions {
    return { maxSteps: state.maxSteps, epsilon: state.epsilon, far: state.far };
}
