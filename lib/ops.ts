// Float64 twins of the operators in shaders/ops/, labelled as their GLSL headers are.
import type { FieldLabel } from './labels.ts';
import { sdBox2, sdCircle } from './sdf.ts';
import { type Vec2, sub } from './vec.ts';

/** shaders/ops/opSmoothUnion.glsl — the polynomial smooth minimum with blend radius k. */
export function opSmoothUnion(a: number, b: number, k: number): number {
    const h = Math.max(k - Math.abs(a - b), 0) / k;
    return Math.min(a, b) - 0.25 * k * h * h;
}

// ---- Boolean and domain operators of Level 2 ----

/** shaders/ops/opUnion.glsl */
export function opUnion(a: number, b: number): number {
    return Math.min(a, b);
}

/** shaders/ops/opIntersection.glsl */
export function opIntersection(a: number, b: number): number {
    return Math.max(a, b);
}

/** shaders/ops/opSubtraction.glsl — b with a cut away. */
export function opSubtraction(a: number, b: number): number {
    return Math.max(-a, b);
}

/** GLSL's mod: x − y·floor(x / y), which (unlike %) is never negative for y > 0. */
export function glslMod(x: number, y: number): number {
    return x - y * Math.floor(x / y);
}

/** shaders/ops/opRepeat.glsl */
export function opRepeat(p: Vec2, period: Vec2): Vec2 {
    return [glslMod(p[0] + 0.5 * period[0], period[0]) - 0.5 * period[0], glslMod(p[1] + 0.5 * period[1], period[1]) - 0.5 * period[1]];
}

/** shaders/ops/opMirror.glsl */
export function opMirror(p: Vec2): Vec2 {
    return [Math.abs(p[0]), p[1]];
}

/** shaders/ops/opWave.glsl */
export function opWave(p: Vec2, amplitude: number, frequency: number): Vec2 {
    return [p[0], p[1] - amplitude * Math.sin(frequency * p[0])];
}

/** The Lipschitz constant opWave gives an exact field: the largest stretch of the map, (s + √(s² + 4)) / 2 with s = a·ω. */
export function waveLipschitz(amplitude: number, frequency: number): number {
    const s = Math.abs(amplitude * frequency);
    return (s + Math.sqrt(s * s + 4)) / 2;
}

const circleA = (p: Vec2) => sdCircle([p[0] + 0.25, p[1]], 0.5);
const boxB = (p: Vec2) => sdBox2([p[0] - 0.3, p[1] - 0.1], [0.45, 0.3]);

const levelTwoLabels: Record<string, FieldLabel> = {
    opUnion: { kind: 'bound', lipschitz: 1, dims: 2, example: (p) => opUnion(circleA(p as Vec2), boxB(p as Vec2)) },
    opIntersection: { kind: 'bound', lipschitz: 1, dims: 2, example: (p) => opIntersection(circleA(p as Vec2), boxB(p as Vec2)) },
    opSubtraction: { kind: 'bound', lipschitz: 1, dims: 2, example: (p) => opSubtraction(circleA(p as Vec2), boxB(p as Vec2)) },
    opRepeat: { kind: 'exact', lipschitz: 1, dims: 2, example: (p) => sdCircle(opRepeat(p as Vec2, [1, 1]), 0.3) },
    opMirror: { kind: 'exact', lipschitz: 1, dims: 2, example: (p) => sdCircle(sub(opMirror(p as Vec2), [0.6, 0.1]), 0.4) },
    opWave: {
        kind: 'not-a-bound', lipschitz: waveLipschitz(0.25, 4), dims: 2,
        example: (p) => sdBox2(opWave(p as Vec2, 0.25, 4), [1.5, 0.15]),
    },
};

// ---- end of the Boolean and domain operators of Level 2 ----

export const operatorLabels: Record<string, FieldLabel> = {
    opSmoothUnion: {
        kind: 'bound', lipschitz: 1, dims: 2,
        example: (p) => opSmoothUnion(sdCircle([p[0] - 0.3, p[1]] as Vec2, 0.4), sdCircle([p[0] + 0.35, p[1] - 0.1] as Vec2, 0.3), 0.3),
    },
    ...levelTwoLabels,
};
