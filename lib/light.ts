// Float64 twins of shaders/light/: the normal, soft shadow and ambient occlusion that Level 4 asks
// of a field, and the landing hero uses. Each loop is its GLSL loop, line for line.
import { FLOAT32_RESOLUTION } from './march.ts';
import { type Vec3, add, along, length, scale, sub } from './vec.ts';

export type Field3 = (p: Vec3) => number;

/** shaders/light/calcNormal.glsl — the tetrahedral 4-sample normal at a hit p reached at ray distance t. */
export function calcNormal(map: Field3, p: Vec3, t: number): Vec3 {
    return calcNormalTetrahedral(map, p, Math.max(1e-3 * t, 1024 * FLOAT32_RESOLUTION * Math.max(length(p), 1)));
}

const TETRAHEDRON: Vec3[] = [[1, -1, -1], [-1, -1, 1], [-1, 1, -1], [1, 1, 1]];

/** shaders/light/calcNormalTetrahedral.glsl — the unit normal from four samples h away on a tetrahedron's corners. */
export function calcNormalTetrahedral(map: Field3, p: Vec3, h: number): Vec3 {
    const g = [0, 0, 0];
    for (const k of TETRAHEDRON) {
        const d = map(along(p, k, h));
        for (let i = 0; i < 3; i++) g[i] += k[i] * d;
    }
    return unitOrZero(g as unknown as Vec3);
}

/** shaders/light/calcNormalCentral.glsl — the unit normal from samples ±h along each axis (6 evaluations). */
export function calcNormalCentral(map: Field3, p: Vec3, h: number): Vec3 {
    const axis = (i: number) => [0, 1, 2].map((j) => (j === i ? h : 0)) as unknown as Vec3;
    return unitOrZero([0, 1, 2].map((i) => map(add(p, axis(i))) - map(sub(p, axis(i)))) as unknown as Vec3);
}

/** shaders/light/calcNormalForward.glsl — the unit normal from the centre and one sample h along each axis (4 evaluations). */
export function calcNormalForward(map: Field3, p: Vec3, h: number): Vec3 {
    const centre = map(p);
    return unitOrZero([0, 1, 2].map((i) => map(add(p, [0, 1, 2].map((j) => (j === i ? h : 0)) as unknown as Vec3)) - centre) as unknown as Vec3);
}

function unitOrZero(g: Vec3): Vec3 {
    const len = length(g);
    return len > 0 ? scale(g, 1 / len) : [0, 0, 0];
}

export const SOFT_SHADOW_STEPS = 48;

/** shaders/light/softShadow.glsl — 1 in the open, 0 when blocked, the penumbra from the closest miss. */
export function softShadow(map: Field3, ro: Vec3, rd: Vec3, tmin: number, tmax: number, k: number): number {
    let light = 1;
    let t = tmin;
    for (let i = 0; i < SOFT_SHADOW_STEPS; i++) {
        const d = map(along(ro, rd, t));
        light = Math.min(light, (k * d) / t);
        if (light <= 0) return 0;
        t += Math.min(Math.max(d, 0.02), 0.4);
        if (t > tmax) break;
    }
    return light * light * (3 - 2 * light);
}

/** shaders/light/ambientOcclusion.glsl — 1 where the space above p along n is open, less where it is crowded. */
export function ambientOcclusion(map: Field3, p: Vec3, n: Vec3): number {
    let occlusion = 0;
    let weight = 1;
    for (let i = 1; i <= 5; i++) {
        const h = 0.02 + 0.1 * i;
        occlusion += weight * (h - map(along(p, n, h)));
        weight *= 0.65;
    }
    return Math.min(Math.max(1 - 1.6 * occlusion, 0), 1);
}
