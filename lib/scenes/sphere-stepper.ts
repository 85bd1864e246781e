// Twin of shaders/scenes/sphere-stepper.frag: the window onto the slice plane, and the stepper's
// ray given in that plane's 2D coordinates.
import type { MarchOptions } from '../march.ts';
import type { Vec2 } from '../vec.ts';
import type { Schema } from '../state.ts';
import { marchSchema } from '../march-knobs.ts';
import { FIELD_CHOICE } from './blob.ts';

export const STEPPER = {
    /** The picture is centred here in plane coordinates; the shorter side spans 2·halfHeight. */
    centre: [-0.25, 0] as Vec2,
    halfHeight: 1.1,
    /** The knobs both Level 3 showpieces start from; 128 steps leave no silhouette pixel of first light exhausted. */
    march: { maxSteps: 128, epsilon: 1e-3, far: 8 } satisfies MarchOptions,
    /** From where the vectors box puts the camera, a little to the left of the big sphere's centre. */
    defaultRay: { origin: [-1.6, 0], angle: 0.15 } as PlaneRay,
    /** The range the ray's start may be dragged over: the picture's extent on a 2:1 canvas. */
    originRange: { x: [-2.4, 1.9], y: [-1.05, 1.05] } as const,
};

/** A ray in a slice plane: where it starts and the angle of its direction from the plane's x axis. */
export type PlaneRay = { origin: Vec2; angle: number };

export function rayDirection2(angle: number): Vec2 {
    return [Math.cos(angle), Math.sin(angle)];
}

/** The plane point under the pixel centred at fragCoord (GL convention, y up). */
export function stepperPoint(fragCoord: Vec2, resolution: Vec2): Vec2 {
    const shorter = Math.min(resolution[0], resolution[1]);
    const unit = (2 * STEPPER.halfHeight) / shorter;
    return [STEPPER.centre[0] + (fragCoord[0] - 0.5 * resolution[0]) * unit, STEPPER.centre[1] + (fragCoord[1] - 0.5 * resolution[1]) * unit];
}

/** The inverse: where plane point q falls on a canvas of this size, in the canvas's own pixels (y down). */
export function stepperCanvasPoint(q: Vec2, resolution: Vec2): Vec2 {
    const shorter = Math.min(resolution[0], resolution[1]);
    const perUnit = shorter / (2 * STEPPER.halfHeight);
    return [0.5 * resolution[0] + (q[0] - STEPPER.centre[0]) * perUnit, 0.5 * resolution[1] - (q[1] - STEPPER.centre[1]) * perUnit];
}

/** The shader's floor under |∇f| when it widens the inking pixel (MIN_GRADIENT). */
export const MIN_GRADIENT = 0.05;

/** The plane units one canvas pixel spans. */
export function stepperPixelSize(resolution: Vec2): number {
    return (2 * STEPPER.halfHeight) / Math.min(resolution[0], resolution[1]);
}

const { x, y } = STEPPER.originRange;
const HALF_TURN = { kind: 'number', min: -Math.PI, max: Math.PI, default: 0 } as const;
const EYE = { kind: 'number', min: -10, max: 10, default: 0 } as const;
const SCREEN = { kind: 'number', min: -4, max: 4, default: 0 } as const;

/**
 * What both Level 3 showpieces show of the shared ray, so either figure's permalink restores it:
 * the ray in its slice, and the pixel of first light that tilted the slice (`pick`: none, still
 * shown in the stepper, or since moved there), with the camera it was picked from (eye, yaw, pitch).
 */
export const VIEW_SCHEMA = {
    originX: { kind: 'number', min: x[0], max: x[1], default: STEPPER.defaultRay.origin[0] },
    originY: { kind: 'number', min: y[0], max: y[1], default: STEPPER.defaultRay.origin[1] },
    angle: { ...HALF_TURN, default: STEPPER.defaultRay.angle },
    pick: { kind: 'choice', options: ['none', 'shown', 'moved'], default: 'none' },
    pickEyeX: EYE, pickEyeY: EYE, pickEyeZ: EYE,
    pickYaw: HALF_TURN, pickPitch: { kind: 'number', min: -1.5, max: 1.5, default: 0 },
    pickU: SCREEN, pickV: SCREEN,
} as const satisfies Schema;

export const VIEW_KEYS = Object.keys(VIEW_SCHEMA) as (keyof typeof VIEW_SCHEMA)[];

export const STEPPER_SCHEMA = {
    ...VIEW_SCHEMA,
    field: FIELD_CHOICE,
    ...marchSchema(STEPPER.march),
} satisfies Schema;
