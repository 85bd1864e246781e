// What the fractal pictures are scored against (Level 5): for each pixel a reference march of the
// same field with a tiny step (f / 20) and a tiny epsilon, and a count of the pixels a faster march
// gets wrong — a miss where the reference hits, or a hit that tunnelled through to a farther surface.
import { type MarchOptions, type MarchResult, raymarch } from '../march.ts';
import { type Vec3, along } from '../vec.ts';
import { type FractalView, type Orbit, FRACTALS, fractalField, fractalRay, orbitEye } from './fractals.ts';
import { screenUv } from './first-light.ts';

export const REFERENCE_MARCH: MarchOptions = { maxSteps: 20_000, epsilon: 1e-4, far: FRACTALS.march.far, lipschitz: 20 };
/** A hit this much beyond the reference's has passed through the surface the reference found. */
export const TUNNEL_TOLERANCE = 0.02;

export type MissReport = { rays: number; referenceHits: number; misses: number; tunnelled: number; falseHits: number };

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
    const report: MissReport = { rays: reference.length, referenceHits: 0, misses: 0, tunnelled: 0, falseHits: 0 };
    reference.forEach((ref, i) => {
        const m = marches[i];
        if (ref.status === 'hit') report.referenceHits++;
        if (ref.status === 'hit' && m.status !== 'hit') report.misses++;
        else if (ref.status === 'hit' && m.t > ref.t + TUNNEL_TOLERANCE) report.tunnelled++;
        else if (ref.status !== 'hit' && m.status === 'hit') report.falseHits++;
    });
    return report;
}

/**
 * How the field's values compare with the room the reference proves there is: at every sample of
 * the march before the reference's hit, the true distance is at most t_ref − t, so f above that
 * overstates it. Returns the share of such samples and the worst ratio f / (t_ref − t).
 */
export function overestimation(view: FractalView, orbit: Orbit, rays: Vec3[], reference: MarchResult[]): { samples: number; share: number; worstRatio: number } {
    const map = fractalField(view);
    const eye = orbitEye(orbit);
    let samples = 0, over = 0, worstRatio = 0;
    rays.forEach((rd, i) => {
        if (reference[i].status !== 'hit') return;
        raymarch(map, eye, rd, { ...FRACTALS.march, lipschitz: REFERENCE_MARCH.lipschitz }, (t) => {
            const room = reference[i].t - t;
            if (room <= 1e-3) return;
            const ratio = map(along(eye, rd, t)) / room;
            samples++;
            if (ratio > 1) over++;
            worstRatio = Math.max(worstRatio, ratio);
        });
    });
    return { samples, share: over / Math.max(samples, 1), worstRatio };
}
