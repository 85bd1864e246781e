// Twin of shaders/scenes/lipschitz-promise.frag: a box's field and two probes p and q (Level 1).
import { sdBox2, sdSegment } from '../sdf.ts';
import { type Rgb, distanceColor } from '../color.ts';
import { drawHandle, drawLine } from '../draw.ts';
import { planePixel, planePoint } from '../plane.ts';
import type { Vec2 } from '../vec.ts';
import type { Schema } from '../state.ts';

export const PROMISE = {
    halfHeight: 1.2,
    halfSize: [0.6, 0.35] as Vec2,
    pointRange: { x: [-1.7, 1.7], y: [-1.1, 1.1] } as const,
};

export function promiseField(p: Vec2): number {
    return sdBox2(p, PROMISE.halfSize);
}

/** Both sides of the promise |f(p) − f(q)| ≤ |p − q|. */
export function promiseSides(p: Vec2, q: Vec2): { change: number; distance: number } {
    return { change: Math.abs(promiseField(p) - promiseField(q)), distance: Math.hypot(p[0] - q[0], p[1] - q[1]) };
}

/** The picture without WebGL2, as the shader paints it: field, both safety circles, both probes. */
export function promiseStillColor(fragCoord: Vec2, resolution: Vec2, p: Vec2, q: Vec2): Rgb {
    const x = planePoint(fragCoord, resolution, PROMISE.halfHeight);
    const pixel = planePixel(resolution, PROMISE.halfHeight);
    const circle = (centre: Vec2) => Math.abs(Math.hypot(x[0] - centre[0], x[1] - centre[1]) - Math.abs(promiseField(centre)));
    let color = distanceColor(promiseField(x), pixel);
    color = drawLine(color, [0.98, 0.84, 0.35, 1], circle(p), pixel, pixel);
    color = drawLine(color, [0.98, 0.84, 0.35, 0.7], circle(q), 0.6 * pixel, pixel);
    color = drawLine(color, [1, 1, 1, 0.6], sdSegment(x, p, q), 0.6 * pixel, pixel);
    return drawHandle(drawHandle(color, x, p, pixel, false), x, q, pixel, false);
}

const { x, y } = PROMISE.pointRange;
export const PROMISE_SCHEMA = {
    px: { kind: 'number', min: x[0], max: x[1], default: -1.25 },
    py: { kind: 'number', min: y[0], max: y[1], default: 0.55 },
    qx: { kind: 'number', min: x[0], max: x[1], default: 0.95 },
    qy: { kind: 'number', min: y[0], max: y[1], default: -0.6 },
} satisfies Schema;
