// Twin of shaders/scenes/fractals.frag (Level 5): the Mandelbulb or the Menger sponge, each inside
// the bounding volume that lets a march skip empty space, seen by an orbiting pinhole camera.
import { pinholeRay } from '../camera.ts';
import { type Rgb, mixRgb, smoothstep } from '../color.ts';
import { MANDELBULB_BAILOUT, sdMandelbulb, sdMenger } from '../fractals.ts';
import { ambientOcclusion, calcNormal } from '../light.ts';
import { type MarchOptions, raymarch } from '../march.ts';
import { sdBox } from '../sdf.ts';
import { type Vec2, type Vec3, along, dot, length, normalize, scale } from '../vec.ts';
import type { Schema } from '../state.ts';
import { formatFixed } from '../format.ts';

export type Fractal = 'mandelbulb' | 'menger';
export type FractalView = { fractal: Fractal; power: number; iterations: number; bounding: boolean; lipschitz: number };
/** Where the camera stands: angles about the origin it looks at, and its distance from it. */
export type Orbit = { yaw: number; pitch: number; distance: number };

/** How far a yaw-and-pitch orbit turns, in radians, per CSS pixel dragged and per arrow key press. */
export const ORBIT_RATE = { perPixel: 0.01, perKey: 0.05 };

export const FRACTALS = {
    focal: 1.8,
    march: { maxSteps: 192, epsilon: 1e-3, far: 8 } satisfies MarchOptions,
    /** Farther than this outside its bounding volume a point is given the volume's distance. */
    boundingMargin: 0.1,
};

/**
 * The radius outside which the Mandelbulb has no surface: an orbit starting at |p| = a > 1 with
 * a^(power−1) > 2 grows at every iteration, so its final r exceeds 1 and the estimate is positive;
 * and past the bailout (2) no iteration runs at all.
 */
export function mandelbulbRadius(power: number): number {
    return Math.min(MANDELBULB_BAILOUT, 2 ** (1 / Math.max(power - 1, 1e-3)));
}

/** The distance to the fractal's bounding volume: a sphere around the bulb, the cube around the sponge. */
export function boundingDistance(p: Vec3, view: FractalView): number {
    return view.fractal === 'menger' ? sdBox(p, [1, 1, 1]) : length(p) - mandelbulbRadius(view.power);
}

export function fractalField(view: FractalView): (p: Vec3) => number {
    const fractal = view.fractal === 'menger'
        ? (p: Vec3) => sdMenger(p, view.iterations)
        : (p: Vec3) => sdMandelbulb(p, view.power, view.iterations);
    if (!view.bounding) return fractal;
    return (p) => {
        const bound = boundingDistance(p, view);
        return bound > FRACTALS.boundingMargin ? bound : fractal(p);
    };
}

export function orbitEye(orbit: Orbit): Vec3 {
    const c = Math.cos(orbit.pitch);
    return scale<Vec3>([c * Math.sin(orbit.yaw), Math.sin(orbit.pitch), c * Math.cos(orbit.yaw)], orbit.distance);
}

/** Whether the camera stands in the solid: every ray's first evaluation is then a hit at t = 0, and the picture one colour. */
export function eyeInSolid(view: FractalView, orbit: Orbit): boolean {
    return fractalField(view)(orbitEye(orbit)) < FRACTALS.march.epsilon;
}

/** The nearest camera distance on the knob's steps, out along the same direction, from which the camera sees the solid from outside. */
export function distanceOutside(view: FractalView, orbit: Orbit): number {
    const { step, max } = FRACTALS_SCHEMA.distance;
    let steps = Math.round(orbit.distance / step);
    while (steps * step < max && eyeInSolid(view, { ...orbit, distance: steps * step })) steps++;
    return Math.min(Number((steps * step).toFixed(2)), max);
}

/** The primary ray of the pixel at screen coordinates uv (the shorter side spans [−1, 1]), looking at the origin. */
export function fractalRay(orbit: Orbit, uv: Vec2): Vec3 {
    return pinholeRay(scale(orbitEye(orbit), -1), uv, FRACTALS.focal);
}

const KEY_DIRECTION = normalize<Vec3>([0.6, 0.8, 0.35]);
const KEY: Rgb = [1.9, 0.78 * 1.9, 0.55 * 1.9];
const SKY: Rgb = [0.32 * 0.7, 0.45 * 0.7, 0.75 * 0.7];
const OUT_OF_STEPS: Rgb = [1, 0.36, 0.2];

/** background() in fractals.frag: a dim vertical gradient, darker toward the corners. */
export function fractalBackground(uv: Vec2): Rgb {
    const vignette = 1 - (0.25 * dot(uv, uv)) / 4;
    return mixRgb([0.018, 0.02, 0.03], [0.05, 0.055, 0.08], 0.5 + 0.5 * uv[1]).map((c) => c * vignette) as Rgb;
}

/** The shader's picture of one pixel, at screen coordinates uv: lit surface, background or orange-red. */
export function fractalColor(view: FractalView, orbit: Orbit, uv: Vec2): Rgb {
    const map = fractalField(view);
    const eye = orbitEye(orbit);
    const rd = fractalRay(orbit, uv);
    const m = raymarch(map, eye, rd, { ...FRACTALS.march, lipschitz: lipschitzOf(view) });
    if (m.status === 'out-of-steps') return OUT_OF_STEPS;
    if (m.status !== 'hit') return fractalBackground(uv);
    const p = along(eye, rd, m.t);
    const n = calcNormal(map, p, m.t);
    const diffuse = Math.max(dot(n, KEY_DIRECTION), 0);
    const openness = ambientOcclusion(map, p, n);
    const albedo = mixRgb([0.95, 0.55, 0.28], [0.35, 0.55, 0.95], smoothstep(0.6, 1.2, length(p)));
    return albedo.map((a, i) => {
        const light = KEY[i] * diffuse * (0.35 + 0.65 * openness) + SKY[i] * (0.6 + 0.4 * n[1]) * openness;
        return Math.pow(1 - Math.exp(-1.3 * a * light), 1 / 2.2);
    }) as Rgb;
}

/** MAP_LIPSCHITZ of the scene: the bulb's step factor, 1 for the sponge (a bound). */
export function lipschitzOf(view: FractalView): number {
    return view.fractal === 'menger' ? 1 : view.lipschitz;
}

const FRACTAL_NAMES: readonly Fractal[] = ['mandelbulb', 'menger'];

/** The fractals figure's state: the field and its knobs, the views, and the orbiting camera. */
export const FRACTALS_SCHEMA = {
    fractal: { kind: 'choice', options: FRACTAL_NAMES, default: 'mandelbulb' as Fractal, label: 'fractal', optionLabels: { mandelbulb: 'Mandelbulb', menger: 'Menger sponge' } },
    power: { kind: 'number', min: 1, max: 16, default: 8, label: 'power', description: 'the power n of z ↦ zⁿ + c', step: 0.25, format: formatFixed(2) },
    bulbIterations: { kind: 'number', min: 1, max: 15, default: 8, integer: true, label: 'iterations', description: 'iterations of the Mandelbulb formula', step: 1, format: formatFixed(0) },
    spongeIterations: { kind: 'number', min: 1, max: 6, default: 4, integer: true, label: 'iterations', description: 'folds of the Menger sponge', step: 1, format: formatFixed(0) },
    lipschitz: { kind: 'number', min: 1, max: 4, default: 1.25, label: 'MAP_LIPSCHITZ', description: 'step factor: each step is f divided by it', step: 0.25, format: formatFixed(2) },
    bounding: { kind: 'boolean', default: true, label: 'bounding volume' },
    stepCost: { kind: 'boolean', default: false, label: 'step-cost view' },
    yaw: { kind: 'number', min: -Math.PI, max: Math.PI, default: 0.6 },
    pitch: { kind: 'number', min: -1.45, max: 1.45, default: 0.45 },
    distance: { kind: 'number', min: 0.3, max: 5, default: 2.7, label: 'camera distance', description: 'distance of the camera from the centre', step: 0.05, format: formatFixed(2) },
} satisfies Schema;
