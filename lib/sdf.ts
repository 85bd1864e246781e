// Float64 twins of the SDF primitives in shaders/sdf/, each labelled as its GLSL header is.
import type { FieldLabel } from './labels.ts';
import { type Vec, type Vec2, type Vec3, length } from './vec.ts';

/** shaders/sdf/sdSphere.glsl */
export function sdSphere(p: Vec3, r: number): number {
    return length(p) - r;
}

/** shaders/sdf/sdCircle.glsl */
export function sdCircle(p: Vec2, r: number): number {
    return length(p as Vec) - r;
}

export const primitiveLabels: Record<string, FieldLabel> = {
    sdSphere: { kind: 'exact', lipschitz: 1, dims: 3, example: (p) => sdSphere(p as Vec3, 0.7) },
    sdCircle: { kind: 'exact', lipschitz: 1, dims: 2, example: (p) => sdCircle(p as Vec2, 0.7) },
};
