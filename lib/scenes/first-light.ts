// Twin of shaders/scenes/first-light.frag: its camera, its pixel layout and its field with the
// failure switches, so tests can say what every pixel of first light must be.
import { pinholeRay } from '../camera.ts';
import { type Vec2, type Vec3, cross, normalize } from '../vec.ts';
import { FIELD_CHOICE } from './blob.ts';
import type { Schema } from '../state.ts';
import { marchSchema } from '../march-knobs.ts';
import { STEPPER, VIEW_SCHEMA } from './sphere-stepper.ts';

export const FIRST_LIGHT = { focal: 1.8 };

// The field switches live with the blob: the stepper marches the same switched field.
export { FIELD_MODES, type FieldMode, firstLightField } from './blob.ts';

/** A pinhole camera: where it stands and which way it looks (never straight up or down). */
export type Camera = { eye: Vec3; forward: Vec3 };

/** The camera's right vector, as pinholeRay builds it. */
export function cameraRight(camera: Camera): Vec3 {
    return normalize(cross(normalize(camera.forward), [0, 1, 0]));
}

/** Screen coordinates of the pixel centred at fragCoord (GL convention, y up): the shorter side spans [−1, 1]. */
export function screenUv(fragCoord: Vec2, resolution: Vec2): Vec2 {
    const shorter = Math.min(resolution[0], resolution[1]);
    return [(2 * fragCoord[0] - resolution[0]) / shorter, (2 * fragCoord[1] - resolution[1]) / shorter];
}

export function cameraRay(camera: Camera, uv: Vec2): Vec3 {
    return pinholeRay(camera.forward, uv, FIRST_LIGHT.focal);
}

/** Both Level 3 showpieces march the same scene, so first light starts from the stepper's knobs. */
export const FIRST_LIGHT_SCHEMA = {
    stepCost: { kind: 'boolean', default: false, label: 'step-cost view' },
    field: FIELD_CHOICE,
    ...marchSchema(STEPPER.march),
    ...VIEW_SCHEMA,
} satisfies Schema;
