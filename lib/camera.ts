// Float64 twin of shaders/camera/pinholeRay.glsl, and the look-at frame it builds.
import { type Vec3, add, cross, normalize, scale, sub } from './vec.ts';

const WORLD_UP: Vec3 = [0, 1, 0];

/** The camera's frame: w forward, u right, v up on the screen (pinholeRay's first three lines). */
export function cameraBasis(forward: Vec3, up: Vec3 = WORLD_UP): { u: Vec3; v: Vec3; w: Vec3 } {
    const w = normalize(forward);
    const u = normalize(cross(w, up));
    return { u, v: cross(u, w), w };
}

/** A look-at camera's frame: from the eye toward the target, with the given up. */
export function lookAtBasis(eye: Vec3, target: Vec3, up: Vec3 = WORLD_UP): { u: Vec3; v: Vec3; w: Vec3 } {
    return cameraBasis(sub(target, eye), up);
}

/** The angle the shorter side of the picture spans for focal length f: 2·atan(1/f). */
export function fieldOfView(focal: number): number {
    return 2 * Math.atan(1 / focal);
}

export function pinholeRay(forward: Vec3, uv: readonly [number, number], focal: number): Vec3 {
    const { u, v, w } = cameraBasis(forward);
    return normalize(add(add(scale(u, uv[0]), scale(v, uv[1])), scale(w, focal)));
}
