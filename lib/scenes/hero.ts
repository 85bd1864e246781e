// Twin of shaders/scenes/hero.frag: the landing page's melting shapes, its camera and pixel layout
// in float64, so tests can say where every primary ray lands and how much sun it gets.
import { pinholeRay } from '../camera.ts';
import { calcNormal, softShadow } from '../light.ts';
import { type MarchOptions, raymarch } from '../march.ts';
import { opSmoothUnion } from '../ops.ts';
import { sdBox, sdPlane, sdSphere, sdTorus } from '../sdf.ts';
import { type Vec2, type Vec3, along, dot, length, normalize, sub } from '../vec.ts';
import type { Rgb } from '../color.ts';
import type { Schema } from '../state.ts';

export const HERO = {
    /** Seconds until the animation repeats exactly. */
    period: 24,
    /** The still frame shown under prefers-reduced-motion: the shapes half-melted, casting long shadows. */
    stillTime: 7.0,
    eye: [0.0, 0.55, 3.2] as Vec3,
    target: [0.0, -0.1, 0.0] as Vec3,
    focal: 2.3,
    blend: 0.38,
    torusTilt: 1.1,
    boxTilt: 0.6,
    /** Every shape and its blend stays within groupRadius of groupCentre. */
    groupCentre: [0, 0.08, 0] as Vec3,
    groupRadius: 1.6,
    /** Farther than this from the group's sphere the field is that sphere's distance; nearer, the blend, held so the two meet here. */
    boundSwitch: 0.6,
    floorHeight: 0.72,
    sunDirection: normalize<Vec3>([-0.55, 0.72, 0.42]),
    shadow: { tmin: 0.02, tmax: 4, k: 10 },
    /** Where the fog starts (FOG_START in skyFog.glsl): just behind the shapes. */
    fogStart: 3.5,
    march: { maxSteps: 128, epsilon: 1e-3, far: 12 } satisfies MarchOptions,
};

/** rotation(a) * v in hero.frag: v turned by angle a, counter-clockwise. */
function rotate(v: Vec2, a: number): Vec2 {
    const c = Math.cos(a);
    const s = Math.sin(a);
    return [c * v[0] - s * v[1], s * v[0] + c * v[1]];
}

/** Where shape i (0 sphere, 1 torus, 2 box) floats at phase φ = 2π·time / period. */
function shapeCentre(i: number, phase: number): Vec3 {
    const orbit = 0.52 + 0.28 * Math.sin(2 * phase);
    const angle = phase + (i * 2 * Math.PI) / 3;
    return [orbit * Math.cos(angle), 0.08 + 0.14 * Math.sin(2 * phase + 2.1 * i), orbit * Math.sin(angle)];
}

/** placeShapes() and shapeDistances() in hero.frag: the three shapes' own distances at this time, before the blend. */
export function heroShapeDistances(time: number): (p: Vec3) => Vec3 {
    const phase = (2 * Math.PI * time) / HERO.period;
    const [sphereCentre, torusCentre, boxCentre] = [0, 1, 2].map((i) => shapeCentre(i, phase));
    return (p) => {
        const sphere = sdSphere(sub(p, sphereCentre), 0.42);
        const t = sub(p, torusCentre);
        const tSpun = rotate([t[0], t[2]], 2 * phase);
        const tTilted = rotate([t[1], tSpun[1]], HERO.torusTilt);
        const torus = sdTorus([tSpun[0], tTilted[0], tTilted[1]], 0.36, 0.12);
        const b = sub(p, boxCentre);
        const bSpun = rotate([b[0], b[2]], -3 * phase);
        const bTilted = rotate([bSpun[0], b[1]], HERO.boxTilt);
        const box = sdBox([bTilted[0], bTilted[1], bSpun[1]], [0.27, 0.27, 0.27]) - 0.04;
        return [sphere, torus, box];
    };
}

/** shapes() in heroField.glsl: far from the group the distance to its bounding sphere; nearer, the blend held between that and 2·switch − that, which meet at the switch. */
export function heroShapes(time: number): (p: Vec3) => number {
    const distances = heroShapeDistances(time);
    return (p) => {
        const bound = length(sub(p, HERO.groupCentre)) - HERO.groupRadius;
        if (bound > HERO.boundSwitch) return bound;
        const [sphere, torus, box] = distances(p);
        const blend = opSmoothUnion(opSmoothUnion(sphere, torus, HERO.blend), box, HERO.blend);
        return Math.max(bound, Math.min(blend, 2 * HERO.boundSwitch - bound));
    };
}

/** map() in hero.frag: the blended shapes and the floor, one field. */
export function heroMap(time: number): (p: Vec3) => number {
    const shapes = heroShapes(time);
    return (p) => Math.min(shapes(p), sdPlane(p, [0, 1, 0], HERO.floorHeight));
}

/** The primary ray through the pixel whose centre is fragCoord (GL convention, y up). */
export function heroPixelRay(fragCoord: Vec2, resolution: Vec2): { ro: Vec3; rd: Vec3 } {
    const shorter = Math.min(resolution[0], resolution[1]);
    const uv: Vec2 = [(2 * fragCoord[0] - resolution[0]) / shorter, (2 * fragCoord[1] - resolution[1]) / shorter];
    return { ro: HERO.eye, rd: pinholeRay(sub(HERO.target, HERO.eye), uv, HERO.focal) };
}

/** How much sun reaches the hit at ray distance t: the RAW_OUTPUT's fourth channel. */
export function heroSunlight(time: number, ro: Vec3, rd: Vec3, t: number): number {
    const map = heroMap(time);
    const p = along(ro, rd, t);
    const n = calcNormal(map, p, t);
    const { tmin, tmax, k } = HERO.shadow;
    return softShadow(map, along(p, n, surfaceOffset(t)), HERO.sunDirection, tmin, tmax, k);
}

/** How far above a hit a secondary ray starts, so it does not find the surface it leaves. */
export function surfaceOffset(t: number): number {
    return 2e-3 * (1 + t);
}

const STILL = { background: [0.055, 0.06, 0.08] as Rgb, floor: [0.02, 0.022, 0.03] as Rgb, shapes: [0.95, 0.55, 0.3] as Rgb };

/**
 * The picture without WebGL2: the same march, normal and soft shadow in float64, lit plainly
 * (sun and sky, no reflection) and gamma corrected; a still for the reader, not the GPU's twin.
 */
export function heroStillColor(fragCoord: Vec2, resolution: Vec2, time: number): Rgb {
    const map = heroMap(time);
    const { ro, rd } = heroPixelRay(fragCoord, resolution);
    const march = raymarch(map, ro, rd, HERO.march);
    if (march.status !== 'hit') return STILL.background;
    const p = along(ro, rd, march.t);
    const n = calcNormal(map, p, march.t);
    const { tmin, tmax, k } = HERO.shadow;
    const diffuse = Math.max(dot(n, HERO.sunDirection), 0);
    const sun = diffuse > 0 ? diffuse * softShadow(map, along(p, n, surfaceOffset(march.t)), HERO.sunDirection, tmin, tmax, k) : 0;
    const onFloor = sdPlane(p, [0, 1, 0], HERO.floorHeight) < heroShapes(time)(p);
    const albedo = onFloor ? STILL.floor : STILL.shapes;
    const linear = albedo.map((c) => c * (2.2 * sun + 0.35 * (0.55 + 0.45 * n[1])));
    const shown = linear.map((c) => Math.pow(1 - Math.exp(-1.2 * c), 1 / 2.2));
    // Fog as in the shader: clear near the shapes, the far floor sinks into the background.
    const haze = Math.max(march.t - HERO.fogStart, 0);
    const clear = Math.exp(-0.07 * haze * haze);
    return shown.map((c, i) => STILL.background[i] + (c - STILL.background[i]) * clear) as Rgb;
}

export const HERO_SCHEMA = {
    paused: { kind: 'boolean', default: false },
    time: {
        kind: 'number', min: 0, max: HERO.period, default: HERO.stillTime,
        label: 'time', description: 'moment of the animation, in seconds', step: 0.05, format: (s: number) => `${s.toFixed(1)} s`,
    },
} satisfies Schema;
