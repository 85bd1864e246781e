// The outside view of widgets/look-at-camera.ts, as geometry: a fixed observer's perspective
// projection, and the lines and circles that show the scene, the camera, its frustum and its rays.
// Pure numbers; widgets/parts/outside-view.ts makes them the shapes it draws.
import { type Basis, lookAt } from '../camera.ts';
import { type Vec2, type Vec3, add, along, scale } from '../vec.ts';
import { LOOK, type Orbit, type RayPath, orbitBasis, orbitEye } from './look-at-camera.ts';

// High above and to one side, so that the orbiting camera circles the scene rather than hiding it.
const OBSERVER = { eye: [-5.4, 10.6, 3.4] as Vec3, target: [0.6, 0.6, 0.5] as Vec3, focal: 2.4 };
const OBSERVER_BASIS: Basis = lookAt(OBSERVER.eye, OBSERVER.target, [0, 1, 0]);

/** A point on the outside view's screen (shorter side spanning [−1, 1]) and its depth. */
export type Projected = { x: number; y: number; depth: number };

/**
 * The point (x, y, z) projected to the outside view's screen, written into `out`; false behind the
 * observer. Numbers in, numbers out: the view projects a few hundred points in every frame of a drag.
 */
export function projectInto(x: number, y: number, z: number, out: Projected): boolean {
    const { eye, focal } = OBSERVER;
    const { right, up, forward } = OBSERVER_BASIS;
    const qx = x - eye[0], qy = y - eye[1], qz = z - eye[2];
    const depth = qx * forward[0] + qy * forward[1] + qz * forward[2];
    if (depth < 0.05) return false;
    out.x = (focal * (qx * right[0] + qy * right[1] + qz * right[2])) / depth;
    out.y = (focal * (qx * up[0] + qy * up[1] + qz * up[2])) / depth;
    out.depth = depth;
    return true;
}

/** The apparent radius on screen of a sphere of radius r at depth. */
export function projectedRadius(r: number, depth: number): number {
    return (OBSERVER.focal * r) / depth;
}

export type Segment = [Vec3, Vec3];

/** The ground's grid of metre lines and the box's twelve edges. */
export function sceneLines(): Segment[] {
    const lines: Segment[] = [];
    for (let i = -3; i <= 3; i++) {
        lines.push([[i, 0, -3], [i, 0, 3]], [[-3, 0, i], [3, 0, i]]);
    }
    const { centre, half } = LOOK.box;
    const corner = (sx: number, sy: number, sz: number): Vec3 => [centre[0] + sx * half[0], centre[1] + sy * half[1], centre[2] + sz * half[2]];
    for (const [a, b] of [[-1, 1], [1, 1], [1, -1], [-1, -1]]) {
        lines.push([corner(a, b, -1), corner(a, b, 1)], [corner(-1, a, b), corner(1, a, b)], [corner(a, -1, b), corner(a, 1, b)]);
    }
    return lines;
}

/**
 * The camera's frustum: from the eye to the four corners of the picture, drawn the same size whatever
 * the focal length (its shorter side 4/3 units across, 1.2 from the eye at f = 1.8), so that a wide
 * lens's frustum stays in the view.
 */
export function frustum(orbit: Orbit, aspect: number, depth = (orbit.focal * 2) / 3): { eye: Vec3; corners: Vec3[] } {
    const eye = orbitEye(orbit);
    const b = orbitBasis(orbit);
    const [hx, hy] = aspect >= 1 ? [aspect, 1] : [1, 1 / aspect];
    const corners = [[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]].map(([x, y]) =>
        add(eye, scale(add(add(scale(b.right, x), scale(b.up, y)), scale(b.forward, orbit.focal)), depth / orbit.focal)));
    return { eye, corners };
}

/** Screen points of the sparse grid of rays the outside view draws: columns × rows pixel centres of the picture. */
export function sparseGrid(aspect: number, columns = 5, rows = 4): Vec2[] {
    const [hx, hy] = aspect >= 1 ? [aspect, 1] : [1, 1 / aspect];
    const points: Vec2[] = [];
    for (let j = 0; j < rows; j++) {
        for (let i = 0; i < columns; i++) points.push([hx * ((2 * i + 1) / columns - 1), hy * ((2 * j + 1) / rows - 1)]);
    }
    return points;
}

/** Where a ray's drawn line ends: its landing point, or a few units out for one that escapes. */
export function rayEnd(path: RayPath): Vec3 {
    return along(path.eye, path.rd, path.march.status === 'hit' ? path.march.t : Math.min(path.march.t, 6));
}
