// Twin of shaders/scenes/look-at-camera.frag: the scene, the orbiting camera and its look-at rays,
// each pixel's colour for the still drawn without WebGL2, and the path of a ray for the outside view.
import { type Basis, basisRay, lookAt } from '../camera.ts';
import { calcNormal } from '../light.ts';
import { type MarchResult, raymarch } from '../march.ts';
import { glslMod, opUnion } from '../ops.ts';
import { sdBox, sdPlane, sdSphere } from '../sdf.ts';
import { type Rgb, mixRgb, smoothstep } from '../color.ts';
import { type Vec2, type Vec3, add, along, dot, scale, sub } from '../vec.ts';
import type { Schema } from '../state.ts';
import { formatFixed } from '../format.ts';

export const LOOK = {
    target: [0.2, 0.35, 0.15] as Vec3,
    /** The camera's distance from the target. */
    radius: 4.2,
    sphere: { centre: [-0.35, 0.5, 0] as Vec3, radius: 0.5 },
    box: { centre: [0.75, 0.35, 0.3] as Vec3, half: [0.35, 0.35, 0.35] as Vec3 },
    toLight: [0.48, 0.8, 0.36] as Vec3,
    /** The ring round the highlighted pixel, in the outside view's colour for its ray. */
    marker: [0.49, 1, 0.66] as Rgb,
    march: { maxSteps: 96, epsilon: 1e-3, far: 30 },
    azimuthRange: [-180, 180] as const,
    elevationRange: [3, 80] as const,
    focalRange: [0.6, 4] as const,
};

/** The orbit and the focal length; pickX, pickY: the screen point (uv) whose ray the outside view follows. */
export const LOOK_AT_SCHEMA = {
    azimuth: { kind: 'number', min: LOOK.azimuthRange[0], max: LOOK.azimuthRange[1], default: 35 },
    elevation: { kind: 'number', min: LOOK.elevationRange[0], max: LOOK.elevationRange[1], default: 20 },
    focal: { kind: 'number', min: LOOK.focalRange[0], max: LOOK.focalRange[1], default: 1.8, label: 'f', description: 'focal length', step: 0.05, format: formatFixed(2) },
    pickX: { kind: 'number', min: -3, max: 3, default: 0 },
    pickY: { kind: 'number', min: -3, max: 3, default: -0.2 },
} satisfies Schema;

const UP: Vec3 = [0, 1, 0];

export type Orbit = { azimuth: number; elevation: number; focal: number };

const ground = (p: Vec3) => sdPlane(p, UP, 0);
const ball = (p: Vec3) => sdSphere(sub(p, LOOK.sphere.centre), LOOK.sphere.radius);
const block = (p: Vec3) => sdBox(sub(p, LOOK.box.centre), LOOK.box.half);

export function lookField(p: Vec3): number {
    return opUnion(ground(p), opUnion(ball(p), block(p)));
}

/** Where the camera stands: on a sphere round the target, azimuth from +z toward +x, elevation above the ground, in degrees. */
export function orbitEye(orbit: Orbit): Vec3 {
    const a = (orbit.azimuth * Math.PI) / 180, e = (orbit.elevation * Math.PI) / 180;
    return add(LOOK.target, scale([Math.cos(e) * Math.sin(a), Math.sin(e), Math.cos(e) * Math.cos(a)], LOOK.radius));
}

export function orbitBasis(orbit: Orbit): Basis {
    return lookAt(orbitEye(orbit), LOOK.target, UP);
}

/** The vertical field of view, in degrees, across the shorter side that uv ∈ [−1, 1] spans. */
export function fieldOfView(focal: number): number {
    return (2 * Math.atan(1 / focal) * 180) / Math.PI;
}

export type RayPath = { eye: Vec3; rd: Vec3; march: MarchResult; samples: { t: number; d: number }[] };

/** The march of the ray through screen point uv, with every sphere it stepped by. */
export function rayPath(orbit: Orbit, uv: Vec2): RayPath {
    const eye = orbitEye(orbit);
    const rd = basisRay(orbitBasis(orbit), uv, orbit.focal);
    const samples: { t: number; d: number }[] = [];
    const march = raymarch(lookField, eye, rd, LOOK.march, (t, d) => samples.push({ t, d }));
    return { eye, rd, march, samples };
}

function albedo(p: Vec3): Rgb {
    const [g, s, b] = [ground(p), ball(p), block(p)];
    if (s <= g && s <= b) return [0.95, 0.55, 0.3];
    if (b <= g) return [0.35, 0.6, 0.95];
    return glslMod(Math.floor(p[0]) + Math.floor(p[2]), 2) < 1 ? [0.62, 0.62, 0.62] : [0.42, 0.42, 0.42];
}

/** The Lambert term of a hit, as RAW_OUTPUT reports it. */
export function lambertOf(path: RayPath): number {
    if (path.march.status !== 'hit') return 0;
    const p = along(path.eye, path.rd, path.march.t);
    return Math.max(dot(calcNormal(lookField, p, path.march.t), LOOK.toLight), 0);
}

/** The pixel's colour as the shader paints it, without the ring. */
export function lookColor(orbit: Orbit, uv: Vec2): Rgb {
    const path = rayPath(orbit, uv);
    if (path.march.status !== 'hit') return mixRgb([0.16, 0.2, 0.27], [0.05, 0.06, 0.09], Math.min(Math.max(path.rd[1] * 2, 0), 1));
    const shade = 0.18 + 0.82 * lambertOf(path);
    return albedo(along(path.eye, path.rd, path.march.t)).map((c) => c * shade) as Rgb;
}

/** The ring round the highlighted pixel, 14 pixels across, as the shader mixes it in. */
export function ringWeight(uv: Vec2, picked: Vec2, shorter: number): number {
    const ring = Math.abs(0.5 * Math.hypot(uv[0] - picked[0], uv[1] - picked[1]) * shorter - 7);
    return 0.9 * (1 - smoothstep(0.5, 2.5, ring));
}
