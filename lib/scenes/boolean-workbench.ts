// Twin of shaders/scenes/boolean-workbench.frag: a circle A and a box B the reader drags, combined by
// union, intersection or subtraction (Level 2), with what each result's label honestly means.
import { operatorLabels, opIntersection, opSubtraction, opUnion } from '../ops.ts';
import { sdBox2, sdCircle } from '../sdf.ts';
import type { FieldLabel } from '../labels.ts';
import type { Vec2 } from '../vec.ts';
import { type Rgb, distanceColor } from '../color.ts';
import { drawHandle, drawLine } from '../draw.ts';
import { planePixel, planePoint } from '../plane.ts';
import type { Schema } from '../state.ts';

export const BOOLEAN_OPS = ['union', 'intersection', 'subtraction'] as const;
export type BooleanOp = (typeof BOOLEAN_OPS)[number];

export const WORKBENCH = {
    halfHeight: 1.2,
    circleRadius: 0.55,
    boxHalfSize: [0.5, 0.35] as Vec2,
    centreRange: { x: [-1.7, 1.7], y: [-1.0, 1.0] } as const,
};

/** What the readout says about where the result is exact: one sentence with the shapes overlapping, one with them apart. */
type Operation = { combine: (a: number, b: number) => number; call: string; formula: string; label: FieldLabel; exactWhere: { overlapping: string; apart: string } };

/** The order here is the shader's u_op index. */
export const OPERATIONS: Record<BooleanOp, Operation> = {
    union: {
        combine: opUnion, call: 'opUnion(a, b)', formula: 'min(a, b)', label: operatorLabels.opUnion,
        exactWhere: {
            overlapping: 'exact outside the result, too small inside where the shapes overlap',
            apart: 'exact everywhere here: the shapes are apart, so every point\'s nearest outline is its own shape\'s',
        },
    },
    intersection: {
        combine: opIntersection, call: 'opIntersection(a, b)', formula: 'max(a, b)', label: operatorLabels.opIntersection,
        exactWhere: {
            overlapping: 'exact inside the result, too small outside it, most of all beyond the corners where the outlines cross',
            apart: 'the shapes are apart, so the result is empty: the field is positive everywhere and nothing is drawn',
        },
    },
    subtraction: {
        combine: opSubtraction, call: 'opSubtraction(a, b)', formula: 'max(−a, b)', label: operatorLabels.opSubtraction,
        exactWhere: {
            overlapping: 'exact inside the result, too small outside it near the bite',
            apart: 'exact everywhere here: the shapes are apart, so the circle bites nothing and the result is the whole box',
        },
    },
};

export function circleField(p: Vec2, centre: Vec2): number {
    return sdCircle([p[0] - centre[0], p[1] - centre[1]], WORKBENCH.circleRadius);
}

export function boxField(p: Vec2, centre: Vec2): number {
    return sdBox2([p[0] - centre[0], p[1] - centre[1]], WORKBENCH.boxHalfSize);
}

/**
 * Whether the circle and the box share area: the box's field at the circle's centre is less than the
 * radius. Neither shape fits inside the other (the circle is taller than the box, the box's corners
 * reach past the radius), so sharing area always means the outlines cross.
 */
export function shapesOverlap(a: Vec2, b: Vec2): boolean {
    return boxField(a, b) < WORKBENCH.circleRadius;
}

export function workbenchField(p: Vec2, op: BooleanOp, a: Vec2, b: Vec2): number {
    return OPERATIONS[op].combine(circleField(p, a), boxField(p, b));
}

/** The picture without WebGL2, as the shader paints it: the result's field, dashed ghosts, both handles. */
export function workbenchStillColor(fragCoord: Vec2, resolution: Vec2, op: BooleanOp, a: Vec2, b: Vec2): Rgb {
    const p = planePoint(fragCoord, resolution, WORKBENCH.halfHeight);
    const pixel = planePixel(resolution, WORKBENCH.halfHeight);
    let color = distanceColor(workbenchField(p, op, a, b), pixel);
    const dash = (p[0] + p[1]) / (12 * pixel);
    const ghost: [number, number, number, number] = [1, 1, 1, dash - Math.floor(dash) >= 0.5 ? 0.55 : 0];
    color = drawLine(color, ghost, Math.abs(circleField(p, a)), 0.6 * pixel, pixel);
    color = drawLine(color, ghost, Math.abs(boxField(p, b)), 0.6 * pixel, pixel);
    return drawHandle(drawHandle(color, p, a, pixel, false), p, b, pixel, false);
}

const { x, y } = WORKBENCH.centreRange;
export const WORKBENCH_SCHEMA = {
    op: {
        kind: 'choice', options: BOOLEAN_OPS, default: 'union' as BooleanOp, label: 'combine',
        optionLabels: Object.fromEntries(BOOLEAN_OPS.map((op) => [op, `${op} ${OPERATIONS[op].formula}`])) as Record<BooleanOp, string>,
    },
    ax: { kind: 'number', min: x[0], max: x[1], default: -0.35 },
    ay: { kind: 'number', min: y[0], max: y[1], default: 0.1 },
    bx: { kind: 'number', min: x[0], max: x[1], default: 0.3 },
    by: { kind: 'number', min: y[0], max: y[1], default: -0.1 },
} satisfies Schema;
