// Twin of shaders/common/planePoint.glsl and the one place that maps between a flat figure's
// pixels, the reader's pointer and field coordinates (Levels 1–2).
import type { Vec2 } from './vec.ts';

/** shaders/common/planePoint.glsl — the field point under fragCoord (GL convention: y up, pixel centres at .5). */
export function planePoint(fragCoord: Vec2, resolution: Vec2, halfHeight: number): Vec2 {
    return [((2 * fragCoord[0] - resolution[0]) / resolution[1]) * halfHeight, ((2 * fragCoord[1] - resolution[1]) / resolution[1]) * halfHeight];
}

/** One pixel's size in field units. */
export function planePixel(resolution: Vec2, halfHeight: number): number {
    return (2 * halfHeight) / resolution[1];
}

/**
 * The field point under a pointer at `offset` CSS pixels from the canvas's top-left corner. The drawing
 * buffer is CSS size × devicePixelRatio (rounded), so CSS pixels are scaled into buffer pixels first.
 */
export function pointerToPlane(offset: Vec2, cssSize: Vec2, buffer: Vec2, halfHeight: number): Vec2 {
    const fragCoord: Vec2 = [(offset[0] * buffer[0]) / cssSize[0], buffer[1] - (offset[1] * buffer[1]) / cssSize[1]];
    return planePoint(fragCoord, buffer, halfHeight);
}

/** The inverse of pointerToPlane: where, in CSS pixels from the top-left corner, a field point is drawn. */
export function planeToPointer(point: Vec2, cssSize: Vec2, halfHeight: number): Vec2 {
    const scale = cssSize[1] / (2 * halfHeight);
    return [0.5 * cssSize[0] + point[0] * scale, 0.5 * cssSize[1] - point[1] * scale];
}
