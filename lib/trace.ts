// Float64 twin of shaders/trace/: shapes found by algebra rather than by marching (Level 5).
import { type Vec3, dot, sub } from './vec.ts';

/** shaders/trace/traceSphere.glsl — the first root t ≥ tmin of the ray against the sphere, or −1. */
export function traceSphere(ro: Vec3, rd: Vec3, centre: Vec3, radius: number, tmin: number): number {
    const oc = sub(ro, centre);
    const b = dot(oc, rd);
    const c = dot(oc, oc) - radius * radius;
    const discriminant = b * b - c;
    if (discriminant < 0) return -1;
    const h = Math.sqrt(discriminant);
    if (-b - h >= tmin) return -b - h;
    if (-b + h >= tmin) return -b + h;
    return -1;
}
