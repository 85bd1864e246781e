// Twin of shaders/scenes/field-views.frag: the shapes the field-views figure offers (Level 1), each
// with its formula, its registry label and the field the shader evaluates.
import { primitiveLabels, sdBox2, sdCircle, sdEllipse, sdEquilateralTriangle, sdSegment } from '../sdf.ts';
import type { FieldLabel } from '../labels.ts';
import type { Vec2 } from '../vec.ts';
import { type Rgb, distanceColor, greyRamp, stripeColor } from '../color.ts';
import { planePixel, planePoint } from '../plane.ts';
import type { Schema } from '../state.ts';

export const SHAPES = ['circle', 'box', 'segment', 'triangle', 'ellipse'] as const;
export type ShapeName = (typeof SHAPES)[number];
export const PAINTS = ['sign', 'stripes', 'grey'] as const;
export type PaintName = (typeof PAINTS)[number];

export const FIELD_VIEWS = { halfHeight: 1.2 };

type Shape = { formula: string; label: FieldLabel; field: (p: Vec2) => number };

/** The order here is the shader's u_shape index. */
export const SHAPE_FIELDS: Record<ShapeName, Shape> = {
    circle: { formula: 'sdCircle(p, 0.8)', label: primitiveLabels.sdCircle, field: (p) => sdCircle(p, 0.8) },
    box: { formula: 'sdBox2(p, vec2(0.9, 0.55))', label: primitiveLabels.sdBox2, field: (p) => sdBox2(p, [0.9, 0.55]) },
    segment: {
        formula: 'sdSegment(p, vec2(-0.8, -0.4), vec2(0.8, 0.4)) - 0.15', label: primitiveLabels.sdSegment,
        field: (p) => sdSegment(p, [-0.8, -0.4], [0.8, 0.4]) - 0.15,
    },
    triangle: { formula: 'sdEquilateralTriangle(p, 0.85)', label: primitiveLabels.sdEquilateralTriangle, field: (p) => sdEquilateralTriangle(p, 0.85) },
    ellipse: { formula: 'sdEllipse(p, vec2(1.1, 0.5))', label: primitiveLabels.sdEllipse, field: (p) => sdEllipse(p, [1.1, 0.5]) },
};

/** The picture without WebGL2, painted as the shader paints it. */
export function fieldViewsStillColor(fragCoord: Vec2, resolution: Vec2, shape: ShapeName, paint: PaintName): Rgb {
    const d = SHAPE_FIELDS[shape].field(planePoint(fragCoord, resolution, FIELD_VIEWS.halfHeight));
    const pixel = planePixel(resolution, FIELD_VIEWS.halfHeight);
    return paint === 'stripes' ? stripeColor(d, pixel) : paint === 'grey' ? greyRamp(d) : distanceColor(d, pixel);
}

export const FIELD_VIEWS_SCHEMA = {
    shape: { kind: 'choice', options: SHAPES, default: 'box' as ShapeName, label: 'shape' },
    paint: {
        kind: 'choice', options: PAINTS, default: 'sign' as PaintName, label: 'paint',
        optionLabels: { sign: 'sign colours', stripes: 'contour stripes', grey: 'grey ramp' },
    },
} satisfies Schema;
