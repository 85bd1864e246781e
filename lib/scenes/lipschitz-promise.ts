// Twin of shaders/scenes/lipschitz-promise.frag: a box's field and two probes p and q (Level 1).
import { sdBox2 } from '../sdf.ts';
import type { Vec2 } from '../vec.ts';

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
