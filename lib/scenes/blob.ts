// Twin of shaders/fields/blobField.glsl, Level 3's scene, and the slice planes the stepper draws it
// in: the horizontal plane through the camera, or a plane tilted about the camera's right vector.
import { opSmoothUnion } from '../ops.ts';
import { sdSphere } from '../sdf.ts';
import { type Vec2, type Vec3, add, cross, dot, normalize, scale, sub } from '../vec.ts';

/** The spheres' centres (all at y = 0.2, the camera's height) and radii, and the blend radius. */
export const BLOB = {
    spheres: [
        { centre: [0.2, 0.2, 0.15] as Vec3, radius: 0.55 },
        { centre: [0.8, 0.2, -0.6] as Vec3, radius: 0.38 },
        { centre: [-0.3, 0.2, -0.62] as Vec3, radius: 0.24 },
    ],
    blend: 0.35,
    /** Where the vectors box says the camera stands. */
    eye: [-1.6, 0.2, 0] as Vec3,
};

/** shaders/fields/blobField.glsl — bound, L = 1 (a smooth union of exact spheres). */
export function blobField(p: Vec3): number {
    const big = sdSphere(sub(p, [0.2, 0.2, 0.15]), 0.55);
    const back = sdSphere(sub(p, [0.8, 0.2, -0.6]), 0.38);
    const small = sdSphere(sub(p, [-0.3, 0.2, -0.62]), 0.24);
    return opSmoothUnion(opSmoothUnion(big, back, 0.35), small, 0.35);
}

/** The "only a bound" box's switches (shaders/fields/blobFieldSwitched.glsl): the true field, or one scaled past or far below it. */
export const FIELD_SCALE = {
    /** FIELD_OVERESTIMATE: the field scaled past L = 1, so leaps overshoot. */
    overestimate: 1.8,
    /** FIELD_TIMID: a bound far below the true distance, so the march runs out of steps. */
    timid: 0.1,
};

export type FieldMode = 'true' | 'overestimate' | 'timid';

export const FIELD_MODES: readonly FieldMode[] = ['true', 'overestimate', 'timid'];

export function firstLightField(mode: FieldMode): (p: Vec3) => number {
    const factor = mode === 'overestimate' ? FIELD_SCALE.overestimate : mode === 'timid' ? FIELD_SCALE.timid : 1;
    return (p) => factor * blobField(p);
}

/** The defines that switch the GLSL field as firstLightField(mode) does. */
export function fieldDefines(mode: FieldMode): { FIELD_OVERESTIMATE: boolean; FIELD_TIMID: boolean } {
    return { FIELD_OVERESTIMATE: mode === 'overestimate', FIELD_TIMID: mode === 'timid' };
}

/** The field knob both Level 3 showpieces share. */
export const FIELD_CHOICE = {
    kind: 'choice', options: FIELD_MODES, default: 'true' as FieldMode, label: 'field',
    optionLabels: { true: 'the true field (L = 1)', overestimate: 'overestimating: 1.8 × the field', timid: 'timid bound: 0.1 × the field' },
} as const;

/** A plane through `origin` with orthonormal in-plane axes: 2D point q is origin + q.x·axisX + q.y·axisY. */
export type SlicePlane = { origin: Vec3; axisX: Vec3; axisY: Vec3 };

/** The camera's horizontal plane seen from above: x to the right, −z up the page. */
export const HORIZONTAL_SLICE: SlicePlane = { origin: [0, 0.2, 0], axisX: [1, 0, 0], axisY: [0, 0, -1] };

export function planePoint(plane: SlicePlane, q: Vec2): Vec3 {
    return add(plane.origin, add(scale(plane.axisX, q[0]), scale(plane.axisY, q[1])));
}

export function planeDirection(plane: SlicePlane, direction: Vec2): Vec3 {
    return add(scale(plane.axisX, direction[0]), scale(plane.axisY, direction[1]));
}

/** The 2D coordinates of a 3D point (or, with origin ignored, a direction) lying in the plane. */
export function planeCoordinates(plane: SlicePlane, p: Vec3): Vec2 {
    const offset = sub(p, plane.origin);
    return [dot(offset, plane.axisX), dot(offset, plane.axisY)];
}

/** The field on the plane: in the horizontal slice, the true field is exactly the smooth union of the three circles. */
export function sliceField(plane: SlicePlane, field: (p: Vec3) => number = blobField): (q: Vec2) => number {
    return (q) => field(planePoint(plane, q));
}

/** The tilt of a plane from the horizontal, in radians. */
export function planeTilt(plane: SlicePlane): number {
    const normal = cross(plane.axisX, plane.axisY);
    return Math.acos(Math.min(1, Math.abs(normal[1])));
}

/**
 * The plane that holds the ray from `eye` along `rd` and the camera's right vector `right`: the
 * horizontal plane through `eye` turned about the axis through `eye` along `right` until it contains the ray.
 * Turning the whole horizontal frame keeps the eye where it was on the stepper's picture.
 */
export function planeThroughRay(eye: Vec3, rd: Vec3, right: Vec3): SlicePlane {
    const axis = normalize(right);
    const flat = normalize(sub(rd, scale(axis, dot(rd, axis))));
    // The angle from the horizontal to the ray's direction within the plane normal to the axis.
    const level = normalize(cross([0, 1, 0], axis));
    const angle = Math.atan2(dot(cross(level, flat), axis), dot(level, flat));
    const turn = (v: Vec3) => rotateAbout(v, axis, angle);
    // The horizontal plane at the eye's height, with the stepper's axes, is what gets turned.
    const levelOrigin: Vec3 = [0, eye[1], 0];
    return {
        origin: add(eye, turn(sub(levelOrigin, eye))),
        axisX: turn(HORIZONTAL_SLICE.axisX),
        axisY: turn(HORIZONTAL_SLICE.axisY),
    };
}

/** Rodrigues' rotation of v about the unit axis by angle. */
function rotateAbout(v: Vec3, axis: Vec3, angle: number): Vec3 {
    const c = Math.cos(angle);
    const s = Math.sin(angle);
    return add(add(scale(v, c), scale(cross(axis, v), s)), scale(axis, dot(axis, v) * (1 - c)));
}
