// Twin of shaders/scenes/distance-probe.frag: a circle's field, and the probe's ruler to the
// nearest point of the circle (Level 1).
import { sdCircle, sdSegment } from '../sdf.ts';
import { type Rgb, distanceColor } from '../color.ts';
import { drawHandle, drawLine } from '../draw.ts';
import { planePixel, planePoint } from '../plane.ts';
import type { Vec2 } from '../vec.ts';
import type { Schema } from '../state.ts';
import { formatFixed } from '../format.ts';

export const PROBE = {
    halfHeight: 1.2,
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

const RULER: [number, number, number, number] = [0.98, 0.84, 0.35, 1];

/** The picture without WebGL2, as the shader paints it: field, level ring, ruler and probe. */
export function probeStillColor(fragCoord: Vec2, resolution: Vec2, probe: Vec2, radius: number): Rgb {
    const p = planePoint(fragCoord, resolution, PROBE.halfHeight);
    const pixel = planePixel(resolution, PROBE.halfHeight);
    const d = probeField(p, radius);
    const nearest = nearestOnCircle(probe, radius);
    let color = distanceColor(d, pixel);
    color = drawLine(color, [1, 1, 1, 0.5], Math.abs(d - probeField(probe, radius)), 0.5 * pixel, pixel);
    color = drawLine(color, RULER, sdSegment(p, probe, nearest), pixel, pixel);
    color = drawLine(color, RULER, Math.hypot(p[0] - nearest[0], p[1] - nearest[1]), 3.5 * pixel, pixel);
    return drawHandle(color, p, probe, pixel, false);
}

export const PROBE_SCHEMA = {
    px: { kind: 'number', min: PROBE.probeRange.x[0], max: PROBE.probeRange.x[1], default: 1.1 },
    py: { kind: 'number', min: PROBE.probeRange.y[0], max: PROBE.probeRange.y[1], default: 0.45 },
    radius: {
        kind: 'number', min: 0.2, max: 1, default: 0.6,
        label: 'r', description: 'radius of the circle', step: 0.01, format: formatFixed(2),
    },
} satisfies Schema;
