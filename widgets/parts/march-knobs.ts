// The three knobs of raymarch(), as defines: MAX_STEPS, SURFACE_EPSILON and FAR_LIMIT, with the
// ranges every widget clamps them to.
import { type Defines, glslFloat, glslInt } from '../../lib/glsl/compose.ts';
import type { MarchOptions } from '../../lib/march.ts';
import { clamp } from './knobs.ts';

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
