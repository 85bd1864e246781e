// Float64 twins of shaders/draw/: lines and handles inked over a flat figure (Levels 1–2), for
// pictures drawn without WebGL2.
import { type Rgb, mixRgb, smoothstep } from './color.ts';
import type { Vec2 } from './vec.ts';

export type Ink = [number, number, number, number];

/** shaders/draw/drawLine.glsl */
export function drawLine(color: Rgb, ink: Ink, distance: number, halfWidth: number, pixel: number): Rgb {
    return mixRgb(color, [ink[0], ink[1], ink[2]], ink[3] * (1 - smoothstep(halfWidth, halfWidth + pixel, distance)));
}

/** shaders/draw/drawHandle.glsl */
export function drawHandle(color: Rgb, p: Vec2, centre: Vec2, pixel: number, selected: boolean): Rgb {
    const r = Math.hypot(p[0] - centre[0], p[1] - centre[1]);
    color = drawLine(color, [0.05, 0.06, 0.08, 0.9], r, 7 * pixel, pixel);
    color = drawLine(color, [1, 1, 1, 1], r, 5 * pixel, pixel);
    if (selected) color = drawLine(color, [1, 1, 1, 1], Math.abs(r - 11 * pixel), pixel, pixel);
    return color;
}
