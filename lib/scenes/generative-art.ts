// Twin of shaders/scenes/generative-art.frag: Level 2's closing figure, a field built from the whole
// algebra — a wave, a mirror, a repeated lattice of dots smoothly joined to a mirrored triangle.
import { opMirror, opRepeat, opSmoothUnion, opWave } from '../ops.ts';
import { sdCircle, sdEquilateralTriangle } from '../sdf.ts';
import type { Vec2 } from '../vec.ts';
import { type Rgb, fract, mixRgb, palette, smoothstep } from '../color.ts';
import { gradientLength2 } from '../analysis.ts';
import { planePixel, planePoint } from '../plane.ts';
import type { Schema } from '../state.ts';
import { formatFixed } from '../format.ts';

export const ART = {
    halfHeight: 1.2,
} as const;

export type ArtState = { period: number; blend: number; warp: number; rings: number; hue: number };

export function artField(p: Vec2, s: ArtState): number {
    const q = opMirror(opWave(p, s.warp, 2.5));
    const cell = opRepeat(q, [s.period, s.period]);
    const dots = sdCircle(cell, 0.16 * s.period);
    const triangle = sdEquilateralTriangle([q[0] - 0.75, q[1] + 0.05], 0.45);
    return opSmoothUnion(dots, triangle, s.blend);
}

/** The picture without WebGL2, as the shader paints it. */
export function artStillColor(fragCoord: Vec2, resolution: Vec2, s: ArtState): Rgb {
    const p = planePoint(fragCoord, resolution, ART.halfHeight);
    const pixel = planePixel(resolution, ART.halfHeight);
    const d = artField(p, s);
    const t = d * s.rings;
    const width = s.rings * gradientLength2((q) => artField(q, s), p, pixel) * pixel;
    let color = palette(Math.floor(t) * 0.13 + s.hue, [0.5, 0.5, 0.5], [0.5, 0.5, 0.5], [1, 1, 1], [0, 0.1, 0.2]);
    const dim = (0.45 + 0.55 * Math.exp(-1.2 * Math.max(d, 0))) * (0.15 + 0.85 * smoothstep(0, 1.5 * width, Math.abs(fract(t + 0.5) - 0.5)));
    color = color.map((c) => c * dim) as Rgb;
    return mixRgb([0.04, 0.05, 0.08], color, smoothstep(-width, width, t));
}

const fixed2 = formatFixed(2);
export const ART_SCHEMA = {
    period: { kind: 'number', min: 0.3, max: 1.2, default: 0.6, label: 'cell', description: 'size of the repeated cell', step: 0.01, format: fixed2 },
    blend: { kind: 'number', min: 0.01, max: 0.8, default: 0.25, label: 'k', description: 'blend radius of the smooth union', step: 0.01, format: fixed2 },
    warp: { kind: 'number', min: 0, max: 0.4, default: 0.15, label: 'wave a', description: 'amplitude of the wave', step: 0.01, format: fixed2 },
    rings: {
        kind: 'number', min: 2, max: 24, default: 12, integer: true,
        label: 'rings', description: 'contour bands per unit of distance', step: 1, format: formatFixed(0),
    },
    hue: { kind: 'number', min: 0, max: 1, default: 0.6, label: 'hue', description: 'where the palette starts', step: 0.01, format: fixed2 },
} satisfies Schema;
