// Float64 twins of shaders/camera/: the pinhole ray (Level 3) and the look-at basis (Level 4).
import { type Vec3, add, cross, normalize, scale, sub } from './vec.ts';

const WORLD_UP: Vec3 = [0, 1, 0];

export function pinholeRay(forward: Vec3, uv: readonly [number, number], focal: number): Vec3 {
    const w = normalize(forward);
    const u = normalize(cross(w, WORLD_UP));
    const v = cross(u, w);
    return normalize(add(add(scale(u, uv[0]), scale(v, uv[1])), scale(w, focal)));
}

export type Basis = { right: Vec3; up: Vec3; forward: Vec3 };

/** shaders/camera/lookAt.glsl — the camera's right, up and forward for an eye looking at target. */
export function lookAt(eye: Vec3, target: Vec3, up: Vec3): Basis {
    const forward = normalize(sub(target, eye));
    const right = normalize(cross(forward, up));
    return { right, up: cross(right, forward), forward };
}

/** The ray direction through screen point uv at focal length focal: normalize(lookAt(…) * vec3(uv, focal)). */
export function basisRay(basis: Basis, uv: readonly [number, number], focal: number): Vec3 {
    return normalize(add(add(scale(basis.right, uv[0]), scale(basis.up, uv[1])), scale(basis.forward, focal)));
}
