// Float64 twins of shaders/draw/: lines and handles inked over a flat figure (Levels 1–2) and the
// stepper's safety circles (Level 3), for pictures drawn without WebGL2.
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

const SAFETY_YELLOW: Rgb = [0.961, 0.835, 0.278];
const SAFETY_DOT_RIM: Rgb = [0.055, 0.067, 0.090];

/** shaders/draw/drawSafetyCircle.glsl */
export function drawSafetyCircle(color: Rgb, p: Vec2, centre: Vec2, radius: number, mark: number, pixel: number): Rgb {
    const r = Math.hypot(p[0] - centre[0], p[1] - centre[1]);
    color = drawLine(color, [...SAFETY_YELLOW, 0.10], r - radius, 0, pixel);
    color = drawLine(color, [...SAFETY_YELLOW, 0.95], Math.abs(r - radius), 0.35 * mark, pixel);
    color = drawLine(color, [...SAFETY_DOT_RIM, 1], r, 3.5 * mark, pixel);
    return drawLine(color, [...SAFETY_YELLOW, 1], r, 1.5 * mark, pixel);
}
