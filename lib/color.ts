// Float64 twin of shaders/color/distanceColor.glsl, for pictures drawn without WebGL2.
export type Rgb = [number, number, number];

function smoothstep(edge0: number, edge1: number, x: number): number {
    const t = Math.min(1, Math.max(0, (x - edge0) / (edge1 - edge0)));
    return t * t * (3 - 2 * t);
}

function fract(x: number): number {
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
