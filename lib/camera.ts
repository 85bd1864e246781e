// Float64 twins of shaders/camera/: the pinhole ray (Level 3) and the look-at frame (Level 4).
import { type Vec3, add, cross, normalize, scale, sub } from './vec.ts';

const WORLD_UP: Vec3 = [0, 1, 0];

/** The camera's frame: w forward, u right, v up on the screen (pinholeRay's first three lines). */
export function cameraBasis(forward: Vec3, up: Vec3 = WORLD_UP): { u: Vec3; v: Vec3; w: Vec3 } {
    const w = normalize(forward);
    const u = normalize(cross(w, up));
    return { u, v: cross(u, w), w };
}

/** The angle the shorter side of the picture spans for focal length f: 2·atan(1/f). */
export function fieldOfView(focal: number): number {
    return 2 * Math.atan(1 / focal);
}

export function pinholeRay(forward: Vec3, uv: readonly [number, number], focal: number): Vec3 {
    const { u, v, w } = cameraBasis(forward);
    return normalize(add(add(scale(u, uv[0]), scale(v, uv[1])), scale(w, focal)));
}

export type Basis = { right: Vec3; up: Vec3; forward: Vec3 };

/** shaders/camera/lookAt.glsl — the camera's right, up and forward for an eye looking at target: pinholeRay's frame, aimed. */
export function lookAt(eye: Vec3, target: Vec3, up: Vec3 = WORLD_UP): Basis {
    const { u, v, w } = cameraBasis(sub(target, eye), up);
    return { right: u, up: v, forward: w };
}

/** The ray direction through screen point uv at focal length focal: normalize(lookAt(…) * vec3(uv, focal)). */
export function basisRay(basis: Basis, uv: readonly [number, number], focal: number): Vec3 {
    return normalize(add(add(scale(basis.right, uv[0]), scale(basis.up, uv[1])), scale(basis.forward, focal)));
}
