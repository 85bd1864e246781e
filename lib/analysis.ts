// Float64 twin of shaders/analysis/: measurements taken of a field rather than fields themselves.
import type { Vec2 } from './vec.ts';

/** shaders/analysis/gradientLength2.glsl — |∇map| at p by central differences h apart. */
export function gradientLength2(map: (p: Vec2) => number, p: Vec2, h: number): number {
    const g: Vec2 = [map([p[0] + h, p[1]]) - map([p[0] - h, p[1]]), map([p[0], p[1] + h]) - map([p[0], p[1] - h])];
    return Math.hypot(g[0], g[1]) / (2 * h);
}

export type Field2 = (p: Vec2) => number;

/** shaders/analysis/gradientForward2.glsl — ∇map from the centre and one sample h along each axis (3 evaluations). */
export function gradientForward2(map: Field2, p: Vec2, h: number): Vec2 {
    const centre = map(p);
    return [(map([p[0] + h, p[1]]) - centre) / h, (map([p[0], p[1] + h]) - centre) / h];
}

/** shaders/analysis/gradientCentral2.glsl — ∇map from samples ±h along each axis (4 evaluations). */
export function gradientCentral2(map: Field2, p: Vec2, h: number): Vec2 {
    return [(map([p[0] + h, p[1]]) - map([p[0] - h, p[1]])) / (2 * h), (map([p[0], p[1] + h]) - map([p[0], p[1] - h])) / (2 * h)];
}

const TRIANGLE: Vec2[] = [[1, 0], [-0.5, 0.8660254037844386], [-0.5, -0.8660254037844386]];

/** shaders/analysis/gradientSimplex2.glsl — ∇map from the three corners of a triangle h around p (3 evaluations). */
export function gradientSimplex2(map: Field2, p: Vec2, h: number): Vec2 {
    const g = [0, 0];
    for (const k of TRIANGLE) {
        const d = map([p[0] + h * k[0], p[1] + h * k[1]]);
        g[0] += k[0] * d;
        g[1] += k[1] * d;
    }
    return [g[0] / (1.5 * h), g[1] / (1.5 * h)];
}
