// Twin of shaders/scenes/distance-probe.frag: a circle's field, and the probe's ruler to the
// nearest point of the circle (Level 1).
import { sdCircle } from '../sdf.ts';
import type { Vec2 } from '../vec.ts';

export const PROBE = {
    halfHeight: 1.2,
    radiusRange: [0.2, 1] as const,
    /** The probe stays where a 3:2 canvas still shows it. */
    probeRange: { x: [-1.7, 1.7], y: [-1.1, 1.1] } as const,
};

export function probeField(p: Vec2, radius: number): number {
    return sdCircle(p, radius);
}

/** The circle's point nearest p: straight out from the centre through p (any point will do for the centre itself). */
export function nearestOnCircle(p: Vec2, radius: number): Vec2 {
    const length = Math.hypot(p[0], p[1]);
    return length === 0 ? [radius, 0] : [(radius * p[0]) / length, (radius * p[1]) / length];
}
