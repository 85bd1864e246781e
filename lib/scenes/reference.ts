// The reference scenes of the numerics suite and the benchmark, in float64: each field, its
// surfaces as polynomials along a ray (lib/roots.ts gives the analytic first root), and a camera.
// The fields are those of shaders/tests/march-rays.frag with its default shape.
import { pinholeRay } from '../camera.ts';
import { type Polynomial, ellipsoidPolynomial, planePolynomial, spherePolynomial, torusPolynomial } from '../roots.ts';
import { type Vec2, type Vec3, sub } from '../vec.ts';
import { DEFAULT_SHAPE, SCENES, sceneMap } from './march-rays.ts';

export type ReferenceScene = {
    name: string;
    /** The SCENE number of shaders/tests/march-rays.frag. */
    glslScene: number;
    map: (p: Vec3) => number;
    polynomials: (ro: Vec3, rd: Vec3) => Polynomial[];
    eye: Vec3;
    target: Vec3;
    focal: number;
    far: number;
};

const UP: Vec3 = [0, 1, 0];
const { ring, tube, axes, height, centre, radius } = DEFAULT_SHAPE;
export const TORUS = { ring, tube };

export const REFERENCE_SCENES: ReferenceScene[] = [
    {
        name: 'sphere', glslScene: SCENES.sphere, eye: [0, 0.6, -3.5], target: [0, 0, 0], focal: 2, far: 20,
        map: sceneMap(SCENES.sphere, DEFAULT_SHAPE),
        polynomials: (ro, rd) => [spherePolynomial(ro, rd, centre, radius)],
    },
    {
        name: 'sphere + ground plane', glslScene: SCENES.sphereGround, eye: [0, 0.8, -4], target: [0, -0.2, 0], focal: 2, far: 40,
        map: sceneMap(SCENES.sphereGround, DEFAULT_SHAPE),
        polynomials: (ro, rd) => [spherePolynomial(ro, rd, centre, radius), planePolynomial(ro, rd, UP, height)],
    },
    {
        name: 'thin torus', glslScene: SCENES.torus, eye: [0, 1.6, -2.6], target: [0, 0, 0], focal: 2, far: 20,
        map: sceneMap(SCENES.torus, DEFAULT_SHAPE),
        polynomials: (ro, rd) => [torusPolynomial(ro, rd, ring, tube)],
    },
    {
        name: 'bound ellipsoid', glslScene: SCENES.ellipsoid, eye: [0.5, 0.9, -3.5], target: [0, 0, 0], focal: 2, far: 20,
        map: sceneMap(SCENES.ellipsoid, DEFAULT_SHAPE),
        polynomials: (ro, rd) => [ellipsoidPolynomial(ro, rd, axes)],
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
