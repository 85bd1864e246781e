// Twin of shaders/scenes/generative-art.frag: Level 2's closing figure, a field built from the whole
// algebra — a wave, a mirror, a repeated lattice of dots smoothly joined to a mirrored triangle.
import { opMirror, opRepeat, opSmoothUnion, opWave } from '../ops.ts';
import { sdCircle, sdEquilateralTriangle } from '../sdf.ts';
import type { Vec2 } from '../vec.ts';

export const ART = {
    halfHeight: 1.2,
    ranges: {
        period: [0.3, 1.2],
        blend: [0.01, 0.8],
        warp: [0, 0.4],
        rings: [2, 24],
        hue: [0, 1],
    },
} as const;

export type ArtState = { period: number; blend: number; warp: number; rings: number; hue: number };

export function artField(p: Vec2, s: ArtState): number {
    const q = opMirror(opWave(p, s.warp, 2.5));
    const cell = opRepeat(q, [s.period, s.period]);
    const dots = sdCircle(cell, 0.16 * s.period);
    const triangle = sdEquilateralTriangle([q[0] - 0.75, q[1] + 0.05], 0.45);
    return opSmoothUnion(dots, triangle, s.blend);
}
