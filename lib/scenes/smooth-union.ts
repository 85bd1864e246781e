// Twin of shaders/scenes/smooth-union.frag: two circles joined by min (left panel) and by the
// smooth minimum with blend radius k (right panel), side by side (Level 2).
import { opSmoothUnion, opUnion } from '../ops.ts';
import { sdCircle } from '../sdf.ts';
import { planePoint } from '../plane.ts';
import type { Vec2 } from '../vec.ts';
import { type Rgb, distanceColor } from '../color.ts';
import { drawLine } from '../draw.ts';
import type { Schema } from '../state.ts';
import { formatFixed } from '../format.ts';

export const SMOOTH = {
    halfHeight: 1.0,
};

export function circleLeft(p: Vec2): number {
    return sdCircle([p[0] + 0.3, p[1] + 0.05], 0.45);
}

export function circleRight(p: Vec2): number {
    return sdCircle([p[0] - 0.4, p[1] - 0.12], 0.32);
}

export function creaseField(p: Vec2): number {
    return opUnion(circleLeft(p), circleRight(p));
}

export function blendField(p: Vec2, k: number): number {
    return opSmoothUnion(circleLeft(p), circleRight(p), k);
}

/** Which panel a pixel falls in (0 crease, 1 blend) and the field point it shows: each panel is half the canvas. */
export function smoothPanelPoint(fragCoord: Vec2, resolution: Vec2): { panel: 0 | 1; p: Vec2 } {
    const half = 0.5 * resolution[0];
    const panel = fragCoord[0] < half ? 0 : 1;
    return { panel, p: planePoint([fragCoord[0] - panel * half, fragCoord[1]], [half, resolution[1]], SMOOTH.halfHeight) };
}

/** The picture without WebGL2, as the shader paints it (the seam left out). */
export function smoothStillColor(fragCoord: Vec2, resolution: Vec2, k: number): Rgb {
    const { panel, p } = smoothPanelPoint(fragCoord, resolution);
    const pixel = (2 * SMOOTH.halfHeight) / resolution[1];
    let color = distanceColor(panel === 0 ? creaseField(p) : blendField(p, k), pixel);
    color = drawLine(color, [1, 1, 1, 0.35], Math.abs(circleLeft(p)), 0.5 * pixel, pixel);
    return drawLine(color, [1, 1, 1, 0.35], Math.abs(circleRight(p)), 0.5 * pixel, pixel);
}

export const SMOOTH_SCHEMA = {
    k: {
        kind: 'number', min: 0.01, max: 1, default: 0.3,
        label: 'k', description: 'blend radius of the smooth minimum', step: 0.01, format: formatFixed(2),
    },
} satisfies Schema;
