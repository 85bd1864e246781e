// The reference scenes of the numerics suite and the benchmark, in float64: each field, its
// surfaces as polynomials along a ray (lib/roots.ts gives the analytic first root), and a camera.
// Twin of the SCENE_* maps in shaders/tests/march-rays.frag.
import { pinholeRay } from '../camera.ts';
import { type Polynomial, ellipsoidPolynomial, planePolynomial, spherePolynomial, torusPolynomial } from '../roots.ts';
import { sdEllipsoid, sdPlane, sdSphere, sdTorus } from '../sdf.ts';
import { type Vec2, type Vec3, sub } from '../vec.ts';

export type ReferenceScene = {
    name: string;
    /** The SCENE_* number of shaders/tests/march-rays.frag. */
    glslScene: number;
    map: (p: Vec3) => number;
    polynomials: (ro: Vec3, rd: Vec3) => Polynomial[];
    eye: Vec3;
    target: Vec3;
    focal: number;
    far: number;
};

const UP: Vec3 = [0, 1, 0];
export const TORUS = { ring: 1, tube: 0.02 };
export const ELLIPSOID_AXES: Vec3 = [1.4, 0.6, 0.9];
export const GROUND_HEIGHT = 1; // the ground is the plane y = −1, under the unit sphere

export const REFERENCE_SCENES: ReferenceScene[] = [
    {
        name: 'sphere', glslScene: 1, eye: [0, 0.6, -3.5], target: [0, 0, 0], focal: 2, far: 20,
        map: (p) => sdSphere(p, 1),
        polynomials: (ro, rd) => [spherePolynomial(ro, rd, [0, 0, 0], 1)],
    },
    {
        name: 'sphere + ground plane', glslScene: 2, eye: [0, 0.8, -4], target: [0, -0.2, 0], focal: 2, far: 40,
        map: (p) => Math.min(sdSphere(p, 1), sdPlane(p, UP, GROUND_HEIGHT)),
        polynomials: (ro, rd) => [spherePolynomial(ro, rd, [0, 0, 0], 1), planePolynomial(ro, rd, UP, GROUND_HEIGHT)],
    },
    {
        name: 'thin torus', glslScene: 3, eye: [0, 1.6, -2.6], target: [0, 0, 0], focal: 2, far: 20,
        map: (p) => sdTorus(p, TORUS.ring, TORUS.tube),
        polynomials: (ro, rd) => [torusPolynomial(ro, rd, TORUS.ring, TORUS.tube)],
    },
    {
        name: 'bound ellipsoid', glslScene: 4, eye: [0.5, 0.9, -3.5], target: [0, 0, 0], focal: 2, far: 20,
        map: (p) => sdEllipsoid(p, ELLIPSOID_AXES),
        polynomials: (ro, rd) => [ellipsoidPolynomial(ro, rd, ELLIPSOID_AXES)],
    },
];

export type CameraRay = { ro: Vec3; rd: Vec3; uv: Vec2 };

/**
 * The ray through each pixel centre of a width × height image, rows bottom-up as gl_FragCoord
 * counts, the shorter side spanning uv ∈ [−1, 1]. One pixel's footprint at distance t is
 * pixelAngle · t.
 */
export function cameraRays(scene: ReferenceScene, width: number, height: number): { rays: CameraRay[]; pixelAngle: number } {
    const shorter = Math.min(width, height);
    const forward = sub(scene.target, scene.eye);
    const rays: CameraRay[] = [];
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const uv: Vec2 = [(2 * (x + 0.5) - width) / shorter, (2 * (y + 0.5) - height) / shorter];
            rays.push({ ro: scene.eye, rd: pinholeRay(forward, uv, scene.focal), uv });
        }
    }
    return { rays, pixelAngle: 2 / shorter / scene.focal };
}
