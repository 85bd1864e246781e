// Float64 twins of shaders/light/ and the light stages of shaders/render/: the normal, Lambert's
// law, hard and soft shadows and ambient occlusion that Level 4 asks of a field, and the landing
// hero uses. Each loop is its GLSL loop, line for line.
import { FLOAT32_RESOLUTION, marchReachedSurface } from './march.ts';
import { type Vec3, add, along, dot, length, scale, sub } from './vec.ts';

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

/** SHADOW_STEPS unless a scene defines it: the shadow march's evaluations at most. */
export const SOFT_SHADOW_STEPS = 48;

/**
 * Called once per evaluation of a shadow march with the parameter, the field value there and the
 * closest miss it implies, as the ratio of distance to t that the penumbra is made from (the probe draws these).
 */
export type ShadowVisitor = (t: number, distance: number, missRatio: number) => void;

/** shaders/light/softShadow.glsl — 1 in the open, 0 when blocked, the penumbra from the closest miss. */
export function softShadow(map: Field3, ro: Vec3, rd: Vec3, tmin: number, tmax: number, k: number, steps = SOFT_SHADOW_STEPS, visit?: ShadowVisitor): number {
    let light = 1;
    let t = tmin;
    for (let i = 0; i < steps; i++) {
        const d = map(along(ro, rd, t));
        visit?.(t, d, d / t);
        light = Math.min(light, (k * d) / t);
        if (light <= 0) return 0;
        t += Math.min(Math.max(d, 0.02), 0.4);
        if (t > tmax) break;
    }
    return light * light * (3 - 2 * light);
}

/** shaders/light/softShadowImproved.glsl — the closest miss estimated between two samples (Aaltonen 2018). */
export function softShadowImproved(map: Field3, ro: Vec3, rd: Vec3, tmin: number, tmax: number, k: number, steps = SOFT_SHADOW_STEPS, visit?: ShadowVisitor): number {
    let light = 1;
    let t = tmin;
    let previous = -1;
    let stride = 0;
    for (let i = 0; i < steps; i++) {
        const d = map(along(ro, rd, t));
        let closest = d;
        let at = t;
        if (previous > 0) {
            const y = (stride * stride + d * d - previous * previous) / (2 * stride);
            if (y > 0 && y < Math.min(d, stride)) {
                closest = Math.sqrt(d * d - y * y);
                at = t - y;
            }
        }
        visit?.(t, d, closest / at);
        light = Math.min(light, (k * closest) / at);
        if (light <= 0) return 0;
        previous = d;
        stride = Math.min(Math.max(d, 0.02), 0.4);
        t += stride;
        if (t > tmax) break;
    }
    return light * light * (3 - 2 * light);
}

/**
 * shaders/render/hardShadow.glsl — 0 if the march toward the light meets a surface before tmax, else 1;
 * its hit test the camera's over the whole path, the camera's distance to ro (`travelled`) plus t.
 */
export function hardShadow(map: Field3, ro: Vec3, rd: Vec3, tmin: number, tmax: number, steps = SOFT_SHADOW_STEPS, visit?: ShadowVisitor, path = { travelled: 0, epsilon: 1e-3 }): number {
    let t = tmin;
    for (let i = 0; i < steps; i++) {
        const d = map(along(ro, rd, t));
        visit?.(t, d, d / t);
        if (marchReachedSurface(d, path.travelled + t, path.epsilon)) return 0;
        t += d;
        if (t > tmax) break;
    }
    return 1;
}

/** shaders/render/lambert.glsl — Lambert's cosine law: n·l, and 0 facing away. */
export function lambert(n: Vec3, l: Vec3): number {
    return Math.max(dot(n, l), 0);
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
