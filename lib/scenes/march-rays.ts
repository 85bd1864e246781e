// Twin of shaders/tests/march-rays.frag: its fields (SCENE 1–7) with their uniforms, and its
// marchers (MARCHER 0–2), so the numerics suite can say what each GPU ray must return.
import { type MarchOptions, type MarchResult, raymarch } from '../march.ts';
import { raymarchAutoRelaxed, raymarchOverRelaxed } from '../march-relaxed.ts';
import { sdEllipsoid, sdPlane, sdSphere, sdTorus } from '../sdf.ts';
import { type Vec3, sub } from '../vec.ts';

export const SCENES = { sphere: 1, sphereGround: 2, torus: 3, ellipsoid: 4, plane: 5, stretchedPlate: 6, brokenBeyond: 7 } as const;
export const MARCHERS = { plain: 0, overRelaxed: 1, autoRelaxed: 2 } as const;
/** Scene brokenBeyond is sphere + ground where x ≤ this, NaN beyond. */
export const BROKEN_BEYOND_X = 0.3;
/** The stretched plate's field grows 3 × as fast as distance. */
export const STRETCHED_PLATE_LIPSCHITZ = 3;

export type Shape = { centre: Vec3; radius: number; ring: number; tube: number; axes: Vec3; normal: Vec3; height: number };

export const DEFAULT_SHAPE: Shape = { centre: [0, 0, 0], radius: 1, ring: 1, tube: 0.02, axes: [1.4, 0.6, 0.9], normal: [0, 1, 0], height: 1 };

/** The shape as the frag's uniforms. */
export function shapeUniforms(shape: Shape): Record<string, number | readonly number[]> {
    return { u_centre: shape.centre, u_radius: shape.radius, u_ring: shape.ring, u_tube: shape.tube, u_axes: shape.axes, u_normal: shape.normal, u_height: shape.height };
}

/** map() of the frag for SCENE = scene. */
export function sceneMap(scene: number, shape: Shape): (p: Vec3) => number {
    switch (scene) {
        case SCENES.sphere: return (p) => sdSphere(sub(p, shape.centre), shape.radius);
        case SCENES.sphereGround: return (p) => Math.min(sdSphere(sub(p, shape.centre), shape.radius), sdPlane(p, [0, 1, 0], shape.height));
        case SCENES.torus: return (p) => sdTorus(p, shape.ring, shape.tube);
        case SCENES.ellipsoid: return (p) => sdEllipsoid(p, shape.axes);
        case SCENES.plane: return (p) => sdPlane(p, shape.normal, shape.height);
        case SCENES.brokenBeyond: {
            const sphereGround = sceneMap(SCENES.sphereGround, shape);
            return (p) => (p[0] > BROKEN_BEYOND_X ? Number.NaN : sphereGround(p));
        }
        default: return (p) => STRETCHED_PLATE_LIPSCHITZ * (Math.abs(p[1]) - shape.tube);
    }
}

/** The frag's main(): MARCHER 0 raymarch, 1 raymarchOverRelaxed with OMEGA, 2 raymarchAutoRelaxed. */
export function marchWith(marcher: number, omega: number, map: (p: Vec3) => number, ro: Vec3, rd: Vec3, options: MarchOptions): MarchResult {
    if (marcher === MARCHERS.overRelaxed) return raymarchOverRelaxed(map, ro, rd, { ...options, omega });
    if (marcher === MARCHERS.autoRelaxed) return raymarchAutoRelaxed(map, ro, rd, options);
    return raymarch(map, ro, rd, options);
}
