// Float64 twins of the SDF primitives in shaders/sdf/, each labelled as its GLSL header is.
import type { FieldLabel } from './labels.ts';
import { type Vec, type Vec2, type Vec3, dot, length } from './vec.ts';

/** shaders/sdf/sdSphere.glsl */
export function sdSphere(p: Vec3, r: number): number {
    return length(p) - r;
}

/** shaders/sdf/sdCircle.glsl */
export function sdCircle(p: Vec2, r: number): number {
    return length(p as Vec) - r;
}

// Level 3's reference scenes: plane, torus, ellipsoid.

/** shaders/sdf/sdPlane.glsl — n of unit length. */
export function sdPlane(p: Vec3, n: Vec3, h: number): number {
    return dot(p, n) + h;
}

/** shaders/sdf/sdTorus.glsl */
export function sdTorus(p: Vec3, R: number, r: number): number {
    const q: Vec2 = [Math.hypot(p[0], p[2]) - R, p[1]];
    return length(q) - r;
}

/** shaders/sdf/sdEllipsoid.glsl — a bound, not the exact distance. */
export function sdEllipsoid(p: Vec3, r: Vec3): number {
    return (length([p[0] / r[0], p[1] / r[1], p[2] / r[2]]) - 1) * Math.min(r[0], r[1], r[2]);
}

export const primitiveLabels: Record<string, FieldLabel> = {
    sdSphere: { kind: 'exact', lipschitz: 1, dims: 3, example: (p) => sdSphere(p as Vec3, 0.7) },
    sdCircle: { kind: 'exact', lipschitz: 1, dims: 2, example: (p) => sdCircle(p as Vec2, 0.7) },
    sdPlane: { kind: 'exact', lipschitz: 1, dims: 3, example: (p) => sdPlane(p as Vec3, [0.48, 0.8, 0.36], 0.3) },
    sdTorus: { kind: 'exact', lipschitz: 1, dims: 3, example: (p) => sdTorus(p as Vec3, 0.8, 0.25) },
    sdEllipsoid: { kind: 'bound', lipschitz: 1, dims: 3, example: (p) => sdEllipsoid(p as Vec3, [1.2, 0.5, 0.8]) },
};
