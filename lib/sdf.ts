// Float64 twins of the SDF primitives in shaders/sdf/, each labelled exact or bound with its
// Lipschitz constant L (|f(p) − f(q)| ≤ L·|p − q|), as its GLSL header says.
import { type Vec, type Vec2, type Vec3, length } from './vec.ts';

export type FieldLabel = { kind: 'exact' | 'bound'; lipschitz: number };

/** shaders/sdf/sdSphere.glsl */
export function sdSphere(p: Vec3, r: number): number {
    return length(p) - r;
}

/** shaders/sdf/sdCircle.glsl */
export function sdCircle(p: Vec2, r: number): number {
    return length(p as Vec) - r;
}

export const primitiveLabels: Record<string, FieldLabel> = {
    sdSphere: { kind: 'exact', lipschitz: 1 },
    sdCircle: { kind: 'exact', lipschitz: 1 },
};
