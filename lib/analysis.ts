// Float64 twin of shaders/analysis/: measurements taken of a field rather than fields themselves.
import type { Vec2 } from './vec.ts';

/** shaders/analysis/gradientLength2.glsl — |∇map| at p by central differences h apart. */
export function gradientLength2(map: (p: Vec2) => number, p: Vec2, h: number): number {
    const g: Vec2 = [map([p[0] + h, p[1]]) - map([p[0] - h, p[1]]), map([p[0], p[1] + h]) - map([p[0], p[1] - h])];
    return Math.hypot(g[0], g[1]) / (2 * h);
}
