// The float64 twins of shaders/march/raymarchOverRelaxed.glsl and raymarchAutoRelaxed.glsl: two
// faster marchers offered beside raymarch (whose ω = 1 stays the default). Both keep raymarch's
// contract (relative epsilon, camera inside = hit at t = 0, out-of-steps, statuses for a bad
// direction or field) and never step past a surface raymarch would find: a relaxed step is kept
// only when the unbounding spheres of its two ends overlap, and otherwise the march backs up to
// the safe point t_prev + f_prev, the exact back-step, also when the step lands where the field is
// not finite. `steps` counts every evaluation, the rejected ones included; `visit` sees every finite one.
import { type MarchOptions, type MarchResult, type MarchVisitor, isFinite32, lipschitzOf, marchDirectionIsUsable, marchReachedSurface, marchStepLeftGap, marchSurfaceDepth } from './march.ts';
import { type Vec, along, dot } from './vec.ts';

export type RelaxedOptions = MarchOptions & {
    /** The over-relaxation factor ω of Keinert et al. 2014, in [1, 2); 1 is plain sphere tracing. */
    omega: number;
};

/** The weight of the newest slope in Bán & Valasek's exponential average (their β). */
export const AUTO_RELAXATION_BETA = 0.3;

/**
 * Over-relaxed sphere tracing after Keinert et al. 2014: step ω·f; when the sphere at the new
 * point does not overlap the previous one (or the new point is inside), return to t_prev + f_prev
 * and continue with ω = 1 for the rest of the march.
 */
export function raymarchOverRelaxed<V extends Vec>(map: (p: V) => number, ro: V, rd: V, options: RelaxedOptions, visit?: MarchVisitor): MarchResult {
    const maxSteps = Number.isFinite(options.maxSteps) ? Math.max(0, Math.floor(options.maxSteps)) : 0;
    const lipschitz = lipschitzOf(options);
    let omega = Number.isFinite(options.omega) ? Math.min(Math.max(options.omega, 1), 1.99) : 1;
    let t = 0;
    let tPrev = 0;
    let dPrev = 0;
    let step = 0;
    if (!marchDirectionIsUsable(dot(rd, rd))) return { t: 0, steps: 0, status: 'miss' };
    for (let i = 0; i < maxSteps; i++) {
        const d = map(along(ro, rd, t)) / lipschitz;
        if (isFinite32(d)) visit?.(t, d);
        // Retreat before judging d: a relaxed step that lands where the field breaks down backs up.
        if (marchStepLeftGap(step, dPrev, d)) {
            omega = 1;
            step = dPrev;
            t = tPrev + dPrev;
            continue;
        }
        if (!isFinite32(d)) return { t, steps: i + 1, status: 'miss' };
        if (marchReachedSurface(d, t, options.epsilon)) return { t: marchSurfaceDepth(t, d), steps: i + 1, status: 'hit' };
        // t + d is known to be clear, so a relaxed step may not carry the ray past the far limit.
        if (t + d > options.far) return { t: t + d, steps: i + 1, status: 'miss' };
        tPrev = t;
        dPrev = d;
        step = omega * d;
        t += step;
    }
    return { t: tPrev + dPrev, steps: maxSteps, status: 'out-of-steps' };
}

/**
 * Automatic step-size relaxation after Bán & Valasek 2023: the field's slope m along the ray is
 * estimated from consecutive samples (an exponential average with weight β), and the next step
 * is the one at which a field of that slope would grow a sphere just touching the current one,
 * f·2/(1 − m): f when heading straight at a wall (m = −1), 2f when running parallel (m = 0).
 * A gap between the spheres backs up to t_prev + f_prev and resets m to −1.
 */
export function raymarchAutoRelaxed<V extends Vec>(map: (p: V) => number, ro: V, rd: V, options: MarchOptions, visit?: MarchVisitor): MarchResult {
    const maxSteps = Number.isFinite(options.maxSteps) ? Math.max(0, Math.floor(options.maxSteps)) : 0;
    const lipschitz = lipschitzOf(options);
    let slope = -1;
    let t = 0;
    let tPrev = 0;
    let dPrev = 0;
    let step = 0;
    if (!marchDirectionIsUsable(dot(rd, rd))) return { t: 0, steps: 0, status: 'miss' };
    for (let i = 0; i < maxSteps; i++) {
        const d = map(along(ro, rd, t)) / lipschitz;
        if (isFinite32(d)) visit?.(t, d);
        // Retreat before judging d: a relaxed step that lands where the field breaks down backs up.
        if (marchStepLeftGap(step, dPrev, d)) {
            slope = -1;
            step = dPrev;
            t = tPrev + dPrev;
            continue;
        }
        if (!isFinite32(d)) return { t, steps: i + 1, status: 'miss' };
        if (i > 0) slope += AUTO_RELAXATION_BETA * ((d - dPrev) / step - slope);
        if (marchReachedSurface(d, t, options.epsilon)) return { t: marchSurfaceDepth(t, d), steps: i + 1, status: 'hit' };
        if (t + d > options.far) return { t: t + d, steps: i + 1, status: 'miss' };
        // m → 1 (the field growing as fast as it can) asks for an unbounded step: cap it at the far limit.
        const omega = Math.max(1, 2 / Math.max(1 - slope, 1e-6));
        tPrev = t;
        dPrev = d;
        step = Math.min(omega * d, options.far - t);
        t += step;
    }
    return { t: tPrev + dPrev, steps: maxSteps, status: 'out-of-steps' };
}
