// What the fractal pictures are scored against (Level 5): for each pixel a reference march of the
// same field with a tiny step (f / 20) and a surface band ten times thinner than the picture's, and
// a count of the pixels a march gets wrong — a miss where the reference hits, or a hit that
// tunnelled through to a farther surface.
import { type MarchOptions, type MarchResult, raymarch } from '../march.ts';
import { type Vec3, along } from '../vec.ts';
import { type FractalView, type Orbit, FRACTALS, fractalField, fractalRay, orbitEye } from './fractals.ts';
import { screenUv } from './first-light.ts';

// The march divides f by L before it compares with ε·t: the band is f ≤ L·ε·t = 1e-4·t.
export const REFERENCE_MARCH: MarchOptions = { maxSteps: 20_000, epsilon: 5e-6, far: FRACTALS.march.far, lipschitz: 20 };
/** A hit this much beyond the reference's has passed through the surface the reference found. */
export const TUNNEL_TOLERANCE = 0.02;

/** misses: passed the far limit where the reference hits; outOfSteps: gave up there; tunnelled: hit a farther surface. */
export type MissReport = { rays: number; referenceHits: number; misses: number; outOfSteps: number; tunnelled: number; falseHits: number };

/** Primary rays of a width × height picture, row by row from the bottom (gl_FragCoord order). */
export function pixelRays(orbit: Orbit, width: number, height: number): Vec3[] {
    const rays: Vec3[] = [];
    for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) rays.push(fractalRay(orbit, screenUv([x + 0.5, y + 0.5], [width, height])));
    return rays;
}

export function referenceMarches(view: FractalView, orbit: Orbit, rays: Vec3[]): MarchResult[] {
    const map = fractalField(view);
    return rays.map((rd) => raymarch(map, orbitEye(orbit), rd, REFERENCE_MARCH));
}

export function scoreAgainstReference(marches: { t: number; status: string }[], reference: MarchResult[]): MissReport {
    const report: MissReport = { rays: reference.length, referenceHits: 0, misses: 0, outOfSteps: 0, tunnelled: 0, falseHits: 0 };
    reference.forEach((ref, i) => {
        const m = marches[i];
        if (ref.status === 'hit') report.referenceHits++;
        if (ref.status === 'hit' && m.status === 'out-of-steps') report.outOfSteps++;
        else if (ref.status === 'hit' && m.status !== 'hit') report.misses++;
        else if (ref.status === 'hit' && m.t > ref.t + TUNNEL_TOLERANCE) report.tunnelled++;
        else if (ref.status !== 'hit' && m.status === 'hit') report.falseHits++;
    });
    return report;
}

/**
 * How the field's values compare with the room the reference proves there is: at every sample of
 * a march at f / lipschitz before the reference's hit q, the true distance is at most |q − p| plus
 * the little f(q) left at the hit, so f above that overstates it. Returns the share of such samples
 * and the worst ratio f(p) / (t_ref − t + f(q)).
 */
export function overestimation(view: FractalView, orbit: Orbit, rays: Vec3[], reference: MarchResult[], lipschitz = 1): { samples: number; share: number; worstRatio: number } {
    const map = fractalField(view);
    const eye = orbitEye(orbit);
    let samples = 0, over = 0, worstRatio = 0;
    rays.forEach((rd, i) => {
        if (reference[i].status !== 'hit') return;
        const left = Math.max(map(along(eye, rd, reference[i].t)), 0);
        raymarch(map, eye, rd, { ...FRACTALS.march, lipschitz }, (t) => {
            const room = reference[i].t - t + left;
            if (t >= reference[i].t || room <= 1e-3) return;
            const ratio = map(along(eye, rd, t)) / room;
            samples++;
            if (ratio > 1) over++;
            worstRatio = Math.max(worstRatio, ratio);
        });
    });
    return { samples, share: over / Math.max(samples, 1), worstRatio };
}
