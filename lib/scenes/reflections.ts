// Twin of shaders/scenes/reflections.frag (Level 5): the mirror sphere among marched shapes, each
// ray's segments up to the bounce count, their surfaces and their evaluations of the field, marched
// or with the sphere traced by its quadratic, and the picture's colour for the no-WebGL2 still.
import { pinholeRay } from '../camera.ts';
import { type Rgb, mixRgb, smoothstep } from '../color.ts';
import { calcNormal } from '../light.ts';
import { type MarchOptions, raymarch } from '../march.ts';
import { sdBox, sdPlane, sdSphere, sdTorus } from '../sdf.ts';
import { traceSphere } from '../trace.ts';
import { type Vec2, type Vec3, add, along, dot, length, normalize, scale, sub } from '../vec.ts';
import type { Schema } from '../state.ts';
import { formatInteger } from '../format.ts';

export const REFLECTIONS = {
    eye: [0, 0.55, 3.6] as Vec3,
    target: [0, -0.05, 0] as Vec3,
    focal: 2,
    mirrorCentre: [0, 0.1, 0] as Vec3,
    mirrorRadius: 0.6,
    floorHeight: 0.5,
    march: { maxSteps: 128, epsilon: 1e-3, far: 10 } satisfies MarchOptions,
    maxBounces: 3,
};

/** Surfaces by number, as the shader's Hit.surface: the four marched shapes, then the mirror sphere. */
export const SURFACES = ['floor', 'torus', 'box', 'ball', 'mirror'] as const;
const MIRROR = 4;

export type ReflectionView = { bounces: number; offset: number; traced: boolean };
export type Hit = { t: number; surface: number; n: Vec3; evaluations: number };
export type Segment = Hit & { ro: Vec3; rd: Vec3 };

export function shapeDistances(p: Vec3): [number, number, number, number] {
    return [
        sdPlane(p, [0, 1, 0], REFLECTIONS.floorHeight),
        sdTorus(sub(p, [-1.35, -0.28, 0.35]), 0.34, 0.13),
        sdBox(sub(p, [1.3, -0.2, 0.3]), [0.26, 0.26, 0.26]) - 0.04,
        sdSphere(sub(p, [0.45, -0.3, 1.05]), 0.2),
    ];
}

const mirrorDistance = (p: Vec3) => sdSphere(sub(p, REFLECTIONS.mirrorCentre), REFLECTIONS.mirrorRadius);

export function reflectionsField(traced: boolean): (p: Vec3) => number {
    return (p) => {
        const marched = Math.min(...shapeDistances(p));
        return traced ? marched : Math.min(marched, mirrorDistance(p));
    };
}

/** castRay() in the shader: the march, its far limit cut to the traced sphere's t when that is nearer, its hit test the band of the path travelled before it. */
export function castRay(ro: Vec3, rd: Vec3, traced: boolean, travelled = 0): Hit {
    const map = reflectionsField(traced);
    const root = traced ? traceSphere(ro, rd, REFLECTIONS.mirrorCentre, REFLECTIONS.mirrorRadius, 0) : -1;
    const far = root >= 0 ? Math.min(REFLECTIONS.march.far, root) : REFLECTIONS.march.far;
    const m = raymarch(map, ro, rd, { ...REFLECTIONS.march, far, travelled });
    if (m.status === 'hit') {
        const p = along(ro, rd, m.t);
        const d = shapeDistances(p);
        const nearest = Math.min(...d);
        const surface = mirrorDistance(p) < nearest ? MIRROR : d.indexOf(nearest);
        return { t: m.t, surface, n: calcNormal(map, p, m.t), evaluations: m.steps + 4 };
    }
    if (root >= 0) return { t: root, surface: MIRROR, n: normalize(sub(along(ro, rd, root), REFLECTIONS.mirrorCentre)), evaluations: m.steps };
    return { t: m.t, surface: -1, n: [0, 0, 0], evaluations: m.steps };
}

export function reflectionsRay(uv: Vec2): Vec3 {
    return pinholeRay(sub(REFLECTIONS.target, REFLECTIONS.eye), uv, REFLECTIONS.focal);
}

function reflect(rd: Vec3, n: Vec3): Vec3 {
    return sub(rd, scale(n, 2 * dot(rd, n)));
}

/** Every segment of the pixel's ray, up to the bounce count; the last one may be a miss (surface −1). */
export function traceBounces(uv: Vec2, view: ReflectionView): Segment[] {
    const segments: Segment[] = [];
    let ro = REFLECTIONS.eye;
    let rd = reflectionsRay(uv);
    let travelled = 0;
    for (let bounce = 0; bounce <= view.bounces; bounce++) {
        const hit = castRay(ro, rd, view.traced, travelled);
        segments.push({ ...hit, ro, rd });
        if (hit.surface < 0) break;
        const p = along(ro, rd, hit.t);
        travelled += hit.t;
        ro = add(p, scale(hit.n, view.offset * REFLECTIONS.march.epsilon * travelled));
        rd = reflect(rd, hit.n);
    }
    return segments;
}

const KEY_DIRECTION = normalize<Vec3>([-0.5, 0.8, 0.45]);
const KEY: Rgb = [1.6, 1.28, 0.96];
const SKY: Rgb = [0.18, 0.252, 0.42];
const REFLECTIVITY = [0.35, 0.2, 0.2, 0.2, 0.85];

export function sky(rd: Vec3): Rgb {
    return mixRgb([0.03, 0.025, 0.03], [0.12, 0.16, 0.28], smoothstep(-0.2, 0.6, rd[1]));
}

export function albedo(surface: number, p: Vec3): Rgb {
    if (surface === 0) {
        const check = (Math.floor(p[0] * 2) + Math.floor(p[2] * 2)) % 2 === 0 ? 0.55 : 0.12;
        const grey = check + (0.335 - check) * smoothstep(3, 7, length(sub(p, REFLECTIONS.eye)));
        return [grey, grey, grey];
    }
    return ([[0, 0, 0], [0.95, 0.45, 0.2], [0.25, 0.5, 0.95], [0.95, 0.8, 0.35], [0.9, 0.92, 0.95]] as Rgb[])[surface];
}

/** The shader's colour of the pixel at screen coordinates uv. */
export function reflectionsColor(uv: Vec2, view: ReflectionView): Rgb {
    let color: Rgb = [0, 0, 0];
    let throughput: Rgb = [1, 1, 1];
    traceBounces(uv, view).forEach((s, bounce) => {
        if (s.surface < 0) {
            color = color.map((c, i) => c + throughput[i] * sky(s.rd)[i]) as Rgb;
            return;
        }
        const p = along(s.ro, s.rd, s.t);
        const k = bounce < view.bounces ? REFLECTIVITY[s.surface] : 0;
        const base = albedo(s.surface, p);
        const diffuse = Math.max(dot(s.n, KEY_DIRECTION), 0);
        color = color.map((c, i) => c + throughput[i] * (1 - k) * base[i] * (KEY[i] * diffuse + SKY[i] * (0.55 + 0.45 * s.n[1]))) as Rgb;
        throughput = throughput.map((x, i) => x * k * base[i]) as Rgb;
    });
    return color.map((c) => Math.pow(1 - Math.exp(-1.3 * c), 1 / 2.2)) as Rgb;
}

/** The reflections figure's state: how many times a ray reflects, where a reflected ray starts, how the sphere is found. */
export const REFLECTIONS_SCHEMA = {
    bounces: { kind: 'number', min: 0, max: REFLECTIONS.maxBounces, default: 2, integer: true, label: 'bounces', description: 'how many times a ray may reflect', step: 1, format: formatInteger },
    offset: {
        kind: 'number', min: 0.01, max: 10, default: 2, label: 'start offset', description: 'how far above the surface a reflected ray starts, in surface bands ε·t',
        step: 0.02, scale: 'log', format: (x: number) => `${x < 0.1 ? x.toFixed(3) : x.toFixed(2)} ε·t`,
    },
    traced: { kind: 'boolean', default: false, label: 'big sphere traced' },
} satisfies Schema;
