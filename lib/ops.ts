// Float64 twins of the operators in shaders/ops/, labelled as their GLSL headers are.
import type { FieldLabel } from './labels.ts';
import { sdCircle } from './sdf.ts';
import type { Vec2 } from './vec.ts';

/** shaders/ops/opSmoothUnion.glsl — the polynomial smooth minimum with blend radius k. */
export function opSmoothUnion(a: number, b: number, k: number): number {
    const h = Math.max(k - Math.abs(a - b), 0) / k;
    return Math.min(a, b) - 0.25 * k * h * h;
}

export const operatorLabels: Record<string, FieldLabel> = {
    opSmoothUnion: {
        kind: 'bound', lipschitz: 1, dims: 2,
        example: (p) => opSmoothUnion(sdCircle([p[0] - 0.3, p[1]] as Vec2, 0.4), sdCircle([p[0] + 0.35, p[1] - 0.1] as Vec2, 0.3), 0.3),
    },
};
