// Float64 twins of the operators in shaders/ops/, labelled as their GLSL headers are.
import type { FieldLabel } from './sdf.ts';

/** shaders/ops/opSmoothUnion.glsl — the polynomial smooth minimum with blend radius k. */
export function opSmoothUnion(a: number, b: number, k: number): number {
    const h = Math.max(k - Math.abs(a - b), 0) / k;
    return Math.min(a, b) - 0.25 * k * h * h;
}

export const operatorLabels: Record<string, FieldLabel> = {
    opSmoothUnion: { kind: 'bound', lipschitz: 1 },
};
