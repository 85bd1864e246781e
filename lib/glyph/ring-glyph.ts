// A glyph drawn from a built-in shape instead of a font (Level 5's live glyph): a ring crossed by a
// slanted bar, with curves, thin strokes and sharp corners, and an exact outline to measure against.
// Tests and the glyph bench use it because a font's rasterization differs from machine to machine.
import { sdCircle, sdSegment } from '../sdf.ts';
import type { Vec2 } from '../vec.ts';
import type { Mask } from './distance-transform.ts';

/** The shape's signed distance at uv (0–1 across the texture, y up): exact outside, and on the outline. */
export function ringGlyphField(uv: Vec2): number {
    const ring = Math.abs(sdCircle([uv[0] - 0.5, uv[1] - 0.5], 0.21)) - 0.045;
    const bar = sdSegment(uv, [0.33, 0.2], [0.7, 0.8]) - 0.03;
    return Math.min(ring, bar);
}

/** A field thresholded at the centres of a resolution × resolution grid: 1 inside. */
export function maskFromField(field: (uv: Vec2) => number, resolution: number): Mask {
    const data = new Uint8Array(resolution * resolution);
    for (let j = 0; j < resolution; j++) {
        for (let i = 0; i < resolution; i++) data[j * resolution + i] = field([(i + 0.5) / resolution, (j + 0.5) / resolution]) < 0 ? 1 : 0;
    }
    return { width: resolution, height: resolution, data };
}
