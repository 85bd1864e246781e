// Float64 twin of shaders/camera/pinholeRay.glsl.
import { type Vec3, add, cross, normalize, scale } from './vec.ts';

const WORLD_UP: Vec3 = [0, 1, 0];

export function pinholeRay(forward: Vec3, uv: readonly [number, number], focal: number): Vec3 {
    const w = normalize(forward);
    const u = normalize(cross(w, WORLD_UP));
    const v = cross(u, w);
    return normalize(add(add(scale(u, uv[0]), scale(v, uv[1])), scale(w, focal)));
}
