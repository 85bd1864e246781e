// Float64 twins of shaders/color/, for pictures drawn without WebGL2.
export type Rgb = [number, number, number];

export function smoothstep(edge0: number, edge1: number, x: number): number {
    const t = Math.min(1, Math.max(0, (x - edge0) / (edge1 - edge0)));
    return t * t * (3 - 2 * t);
}

export function fract(x: number): number {
    return x - Math.floor(x);
}

export function distanceColor(d: number, pixel: number): Rgb {
    const base: Rgb = d < 0 ? [0.32, 0.62, 0.98] : [0.98, 0.62, 0.28];
    const shade = 0.35 + 0.65 * (1 - Math.exp(-4 * Math.abs(d)));
    const contour = Math.abs(fract(d / 0.1 + 0.5) - 0.5) * 0.1;
    const line = 0.55 + 0.45 * smoothstep(0, 1.2 * pixel, contour);
    const zero = 1 - smoothstep(0.5 * pixel, 2 * pixel, Math.abs(d));
    return base.map((c) => c * shade * line * (1 - zero) + zero) as Rgb;
}

// ---- the paintings of Levels 1–2 ----

/** shaders/color/stripeColor.glsl */
export function stripeColor(d: number, pixel: number): Rgb {
    const tint: Rgb = d < 0 ? [0.55, 0.75, 1] : [1, 0.8, 0.6];
    let light = Math.floor(d / 0.1) % 2 === 0 ? 1 : 0;
    const toEdge = Math.abs(fract(d / 0.1 + 0.5) - 0.5) * 0.1;
    light = 0.5 + (light - 0.5) * smoothstep(0, pixel, toEdge);
    return tint.map((c) => c * (0.16 + (0.9 - 0.16) * light)) as Rgb;
}

/** shaders/color/greyRamp.glsl */
export function greyRamp(d: number): Rgb {
    const grey = Math.min(1, Math.max(0, 0.5 + 0.4 * d));
    return [grey, grey, grey];
}

/** shaders/color/gradientColor.glsl */
export function gradientColor(g: number): Rgb {
    const blue: Rgb = [0.32, 0.62, 0.98];
    if (g > 1.02) return mixRgb([1, 0.62, 0.2], [1, 0.2, 0.12], smoothstep(1, 2, g));
    if (g < 0.98) return mixRgb([0.12, 0.14, 0.2], blue, smoothstep(0, 1, g) * 0.8);
    return blue;
}

/** shaders/color/palette.glsl */
export function palette(t: number, a: Rgb, b: Rgb, c: Rgb, d: Rgb): Rgb {
    return a.map((ai, i) => ai + b[i] * Math.cos(2 * Math.PI * (c[i] * t + d[i]))) as Rgb;
}

/** GLSL's mix for colours. */
export function mixRgb(from: Rgb, to: Rgb, t: number): Rgb {
    return from.map((x, i) => x + (to[i] - x) * t) as Rgb;
}

// ---- end of the paintings of Levels 1–2 ----

const VIRIDIS = [
    [0.2777273272234177, 0.005407344544966578, 0.3340998053353061],
    [0.1050930431085774, 1.404613529898575, 1.384590162594685],
    [-0.3308618287255563, 0.214847559468213, 0.09509516302823659],
    [-4.634230498983486, -5.799100973351585, -19.33244095627987],
    [6.228269936347081, 14.17993336680509, 56.69055260068105],
    [4.776384997670288, -13.74514537774601, -65.35303263337234],
    [-5.435455855934631, 4.645852612178535, 26.3124352495832],
] as const;

/** shaders/color/viridis.glsl (Level 3's step-cost view and its legend) — the same polynomial, evaluated by Horner's rule as the GLSL does. */
export function viridis(x: number): Rgb {
    const t = Math.min(1, Math.max(0, x));
    const channel = (c: 0 | 1 | 2) => VIRIDIS.reduceRight((sum, row) => row[c] + t * sum, 0);
    return [channel(0), channel(1), channel(2)];
}
