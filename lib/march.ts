// The float64 twin of shaders/march/raymarch.glsl (and raymarch2.glsl): the reference every GPU
// march is checked against. The loop is the GLSL loop, line for line.
import { type Vec, along, dot } from './vec.ts';

export type MarchStatus = 'hit' | 'miss' | 'out-of-steps';
/** The GLSL status codes of march.glsl (MARCH_HIT = 1, MARCH_MISS = 2, MARCH_OUT_OF_STEPS = 3), by number. */
export const MARCH_STATUS_BY_CODE: Readonly<Record<number, MarchStatus>> = { 1: 'hit', 2: 'miss', 3: 'out-of-steps' };
export type MarchResult = { t: number; steps: number; status: MarchStatus };
export type MarchOptions = {
    /** Evaluations of the field at most; the loop's bound. */
    maxSteps: number;
    /** Relative surface epsilon: a hit is f ≤ max(epsilon, FLOAT32_RESOLUTION) · t. */
    epsilon: number;
    /** A march whose t passes this is a miss. */
    far: number;
    /**
     * The scene field's Lipschitz constant L when it exceeds 1 (a property of the field, not a
     * knob): every value is divided by it, so each step is f / L. GLSL: #define MAP_LIPSCHITZ.
     */
    lipschitz?: number;
    /**
     * How far the path had come before this march began (a reflected ray's bounce: the ray up to
     * its start): the hit test is the band of the whole path, f ≤ ε · (travelled + t). GLSL: #define MARCH_TRAVELLED.
     */
    travelled?: number;
};
/** Called once per evaluation with the parameter and the field value there (the stepper draws these). */
export type MarchVisitor = (t: number, distance: number) => void;

export const FLOAT32_RESOLUTION = 1.1920929e-7;
/** The smallest normal float32; GPUs flush anything smaller to 0. */
export const FLOAT32_MIN_NORMAL = 1.17549435e-38;

export function raymarch<V extends Vec>(map: (p: V) => number, ro: V, rd: V, options: MarchOptions, visit?: MarchVisitor): MarchResult {
    const maxSteps = Number.isFinite(options.maxSteps) ? Math.max(0, Math.floor(options.maxSteps)) : 0;
    const lipschitz = lipschitzOf(options);
    const travelled = options.travelled ?? 0;
    let t = 0;
    if (!marchDirectionIsUsable(dot(rd, rd))) return { t: 0, steps: 0, status: 'miss' };
    for (let i = 0; i < maxSteps; i++) {
        const d = map(along(ro, rd, t)) / lipschitz;
        if (!isFinite32(d)) return { t, steps: i + 1, status: 'miss' };
        visit?.(t, d);
        if (marchReachedSurface(d, travelled + t, options.epsilon)) return { t: marchSurfaceDepth(t, d), steps: i + 1, status: 'hit' };
        t += d;
        if (t > options.far) return { t, steps: i + 1, status: 'miss' };
    }
    return { t, steps: maxSteps, status: 'out-of-steps' };
}

/**
 * marchDirectionIsUsable() of march.glsl: the squared length dot(rd, rd), rounded to float32 as the
 * GPU computes it, is a normal finite number. |rd| below about 1e-19 squares to a subnormal, which
 * the GPU flushes to 0 and rejects; so does the twin.
 */
export function marchDirectionIsUsable(lengthSquared: number): boolean {
    const rounded = Math.fround(lengthSquared);
    return rounded >= FLOAT32_MIN_NORMAL && isFinite32(rounded);
}

/** marchReachedSurface() of march.glsl: d within the relative band max(ε, 2⁻²³)·t. */
export function marchReachedSurface(d: number, t: number, epsilon: number): boolean {
    return d <= Math.max(epsilon, FLOAT32_RESOLUTION) * t;
}

/**
 * marchSurfaceDepth() of march.glsl: a hit's t is one sphere step past its last sample, t + d,
 * which never passes the first root (the proof is beside the GLSL).
 */
export function marchSurfaceDepth(t: number, d: number): number {
    return t + Math.max(d, 0);
}

/** marchStepLeftGap() of march.glsl: a relaxed step not covered by its two spheres, a non-finite d included. */
export function marchStepLeftGap(step: number, dPrev: number, d: number): boolean {
    return step > dPrev && (!isFinite32(d) || d < 0 || step > dPrev + d);
}

// Mirrors marchValueIsFinite() in march.glsl, whose bound is the float32 range.
export function isFinite32(x: number): boolean {
    return Math.abs(x) < 3.0e38;
}

/** MAP_LIPSCHITZ of march.glsl: the option when it is a positive finite number, else 1. */
export function lipschitzOf(options: MarchOptions): number {
    const lipschitz = options.lipschitz ?? 1;
    return Number.isFinite(lipschitz) && lipschitz > 0 ? lipschitz : 1;
}
