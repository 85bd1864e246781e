// Float64 twins of the SDF primitives in shaders/sdf/, each labelled as its GLSL header is.
import type { FieldLabel } from './labels.ts';
import { fractalLabels } from './fractals.ts';
import { type Vec, type Vec2, type Vec3, dot, length, sub } from './vec.ts';

/** shaders/sdf/sdSphere.glsl */
export function sdSphere(p: Vec3, r: number): number {
    return length(p) - r;
}

/** shaders/sdf/sdCircle.glsl */
export function sdCircle(p: Vec2, r: number): number {
    return length(p as Vec) - r;
}

// ---- 2D primitives of Levels 1–2 ----

/** shaders/sdf/sdBox2.glsl */
export function sdBox2(p: Vec2, halfSize: Vec2): number {
    const d: Vec2 = [Math.abs(p[0]) - halfSize[0], Math.abs(p[1]) - halfSize[1]];
    return length([Math.max(d[0], 0), Math.max(d[1], 0)]) + Math.min(Math.max(d[0], d[1]), 0);
}

/** shaders/sdf/sdSegment.glsl */
export function sdSegment(p: Vec2, a: Vec2, b: Vec2): number {
    const pa = sub(p, a), ba = sub(b, a);
    const h = Math.min(Math.max(dot(pa, ba) / Math.max(dot(ba, ba), 1e-12), 0), 1);
    return length([pa[0] - ba[0] * h, pa[1] - ba[1] * h]);
}

/** shaders/sdf/sdEquilateralTriangle.glsl */
export function sdEquilateralTriangle(point: Vec2, r: number): number {
    const k = Math.sqrt(3);
    let p: Vec2 = [Math.abs(point[0]) - r, point[1] + r / k];
    if (p[0] + k * p[1] > 0) p = [(p[0] - k * p[1]) / 2, (-k * p[0] - p[1]) / 2];
    p = [p[0] - Math.min(Math.max(p[0], -2 * r), 0), p[1]];
    return -length(p) * Math.sign(p[1]);
}

/** shaders/sdf/sdEllipse.glsl */
export function sdEllipse(p: Vec2, radii: Vec2): number {
    return (length([p[0] / radii[0], p[1] / radii[1]]) - 1) * Math.min(radii[0], radii[1]);
}

const levelOneAndTwoLabels: Record<string, FieldLabel> = {
    sdBox2: { kind: 'exact', lipschitz: 1, dims: 2, example: (p) => sdBox2(p as Vec2, [0.7, 0.4]) },
    sdSegment: { kind: 'exact', lipschitz: 1, dims: 2, example: (p) => sdSegment(p as Vec2, [-0.6, -0.3], [0.5, 0.4]) },
    sdEquilateralTriangle: { kind: 'exact', lipschitz: 1, dims: 2, example: (p) => sdEquilateralTriangle(p as Vec2, 0.6) },
    sdEllipse: { kind: 'bound', lipschitz: 1, dims: 2, example: (p) => sdEllipse(p as Vec2, [0.8, 0.45]) },
};

// ---- end of the 2D primitives of Levels 1–2 ----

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

/** shaders/sdf/sdBox.glsl */
export function sdBox(p: Vec3, b: Vec3): number {
    const q = [Math.abs(p[0]) - b[0], Math.abs(p[1]) - b[1], Math.abs(p[2]) - b[2]];
    return length([Math.max(q[0], 0), Math.max(q[1], 0), Math.max(q[2], 0)]) + Math.min(Math.max(q[0], Math.max(q[1], q[2])), 0);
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
    sdBox: { kind: 'exact', lipschitz: 1, dims: 3, example: (p) => sdBox(p as Vec3, [0.5, 0.3, 0.4]) },
    sdEllipsoid: { kind: 'bound', lipschitz: 1, dims: 3, example: (p) => sdEllipsoid(p as Vec3, [1.2, 0.5, 0.8]) },
    ...levelOneAndTwoLabels,
    ...fractalLabels(),
};
