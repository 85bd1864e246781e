// Level 3's scene twin: the blob's horizontal slice is the smooth union of three circles, the
// tilted slice planes hold the rays they are built for, and the shared ray keeps the stepper and
// first light on one ray.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { BLOB, HORIZONTAL_SLICE, blobField, planeCoordinates, planeDirection, planePoint, planeThroughRay, planeTilt, sliceField } from '../../lib/scenes/blob.ts';
import { cameraRay, cameraRight, firstLightField, FIRST_LIGHT } from '../../lib/scenes/first-light.ts';
import { STEPPER, rayDirection2, stepperCanvasPoint, stepperPoint } from '../../lib/scenes/sphere-stepper.ts';
import { opSmoothUnion } from '../../lib/ops.ts';
import { sdCircle } from '../../lib/sdf.ts';
import { raymarch } from '../../lib/march.ts';
import { type Vec2, type Vec3, cross, dot, length, sub } from '../../lib/vec.ts';
import { SharedRay } from '../../widgets/parts/shared-ray.ts';
import { viridis } from '../../lib/color.ts';
import { seededRandom } from '../helpers/random.ts';

const close = (a: number, b: number, tolerance = 1e-12) => Math.abs(a - b) <= tolerance;

describe('Level 3 scene twin', () => {
    test('the horizontal slice through the camera is the smooth union of three circles', () => {
        const random = seededRandom(3);
        const circles = BLOB.spheres.map((s) => ({ centre: [s.centre[0], -s.centre[2]] as Vec2, radius: s.radius }));
        for (const s of BLOB.spheres) assert.equal(s.centre[1], BLOB.eye[1], 'every centre lies at the camera height');
        const slice = sliceField(HORIZONTAL_SLICE);
        for (let i = 0; i < 2000; i++) {
            const q: Vec2 = [random() * 5 - 2.5, random() * 2.4 - 1.2];
            const [a, b, c] = circles.map((k) => sdCircle(sub(q, k.centre), k.radius));
            const expected = opSmoothUnion(opSmoothUnion(a, b, BLOB.blend), c, BLOB.blend);
            assert.ok(close(slice(q), expected, 1e-12), `at ${q}: ${slice(q)} vs ${expected}`);
        }
    });

    test('the blob field is 1-Lipschitz, as its header claims', () => {
        const random = seededRandom(5);
        for (let i = 0; i < 5000; i++) {
            const p: Vec3 = [random() * 4 - 2, random() * 2 - 0.8, random() * 3 - 1.5];
            const q: Vec3 = [p[0] + (random() - 0.5) * 0.2, p[1] + (random() - 0.5) * 0.2, p[2] + (random() - 0.5) * 0.2];
            assert.ok(Math.abs(blobField(p) - blobField(q)) <= length(sub(p, q)) * (1 + 1e-9));
        }
    });

    test('a plane built through a ray contains the ray, keeps the eye where it was, and tilts by the ray’s elevation', () => {
        const random = seededRandom(9);
        const camera = { eye: BLOB.eye, forward: [1, 0, 0.2] as Vec3 };
        for (let i = 0; i < 200; i++) {
            const uv: Vec2 = [random() * 4 - 2, random() * 2 - 1];
            const rd = cameraRay(camera, uv);
            const plane = planeThroughRay(camera.eye, rd, cameraRight(camera));
            const normal = cross(plane.axisX, plane.axisY);
            assert.ok(close(dot(plane.axisX, plane.axisY), 0) && close(length(plane.axisX), 1) && close(length(plane.axisY), 1));
            assert.ok(close(dot(sub(camera.eye, plane.origin), normal), 0), 'the eye lies in the plane');
            assert.ok(close(dot(rd, normal), 0), 'the ray lies in the plane');
            assert.ok(close(dot(cameraRight(camera), normal), 0), 'the camera’s right vector lies in the plane');
            const eye2 = planeCoordinates(plane, camera.eye);
            assert.ok(close(eye2[0], camera.eye[0], 1e-12) && close(eye2[1], -camera.eye[2], 1e-12), `eye moved to ${eye2}`);
            // The camera looks level, so the plane tilts by the pixel's elevation above the horizon.
            const elevation = Math.atan(Math.abs(uv[1]) / FIRST_LIGHT.focal);
            assert.ok(close(planeTilt(plane), elevation, 1e-9), `tilt ${planeTilt(plane)}, elevation ${elevation}`);
        }
        const level = planeThroughRay(BLOB.eye, cameraRay({ eye: BLOB.eye, forward: [1, 0, 0] }, [0.7, 0]), [0, 0, 1]);
        assert.ok(planeTilt(level) < 1e-12, 'a horizontal ray gives the horizontal plane');
    });

    test('the stepper’s canvas mapping and its inverse agree', () => {
        for (const q of [[-1.6, 0], [0.2, -0.15], [1.5, 0.9]] as Vec2[]) {
            const size: Vec2 = [800, 400];
            const c = stepperCanvasPoint(q, size);
            const back = stepperPoint([c[0], size[1] - c[1]], size);
            assert.ok(close(back[0], q[0], 1e-12) && close(back[1], q[1], 1e-12));
        }
    });

    test('in the stepper’s slice a grazing ray costs many more steps than a head-on one', () => {
        const slice = sliceField(HORIZONTAL_SLICE);
        const march = (degrees: number) => raymarch(slice, STEPPER.defaultRay.origin, rayDirection2((degrees * Math.PI) / 180), STEPPER.march);
        const headOn = march(-4.76);
        const grazing = march(-22.45);
        assert.equal(headOn.status, 'hit');
        assert.equal(grazing.status, 'hit');
        assert.ok(headOn.steps <= 4, `head-on: ${headOn.steps} steps`);
        assert.ok(grazing.steps >= 5 * headOn.steps, `grazing: ${grazing.steps} steps`);
    });

    test('the failure switches scale the field: overestimating by 1.8, timid by 0.1', () => {
        const p: Vec3 = [-1, 0.5, 0.3];
        assert.ok(close(firstLightField('overestimate')(p), 1.8 * blobField(p)));
        assert.ok(close(firstLightField('timid')(p), 0.1 * blobField(p)));
        assert.equal(firstLightField('true')(p), blobField(p));
    });
});

describe('the shared ray', () => {
    test('first light’s camera stands on the stepper’s ray and looks along it', () => {
        const shared = new SharedRay(STEPPER.defaultRay);
        shared.moveRay({ origin: [-1.2, 0.3], angle: -0.4 });
        const { ro, rd } = shared.ray3;
        assert.deepEqual(shared.camera, { eye: ro, forward: rd });
        assert.deepEqual(ro, planePoint(HORIZONTAL_SLICE, [-1.2, 0.3]));
        assert.equal(ro[1], BLOB.eye[1]);
    });

    test('picking a pixel puts that pixel’s ray into the stepper, in the plane through it and the camera’s right vector', () => {
        const shared = new SharedRay(STEPPER.defaultRay);
        const before = shared.camera;
        const changes: string[] = [];
        shared.subscribe(({ source }) => changes.push(source));
        shared.pickPixel([0.4, 0.35]);
        assert.deepEqual(changes, ['first-light']);
        assert.deepEqual(shared.camera, before, 'the camera stays put');
        const expected = cameraRay(before, [0.4, 0.35]);
        const { ro, rd } = shared.ray3;
        for (let i = 0; i < 3; i++) {
            assert.ok(close(ro[i], before.eye[i], 1e-12));
            assert.ok(close(rd[i], expected[i], 1e-12));
        }
        assert.ok(planeTilt(shared.plane) > 0.1);
        const inPlane = planeDirection({ ...shared.plane, origin: [0, 0, 0] }, rayDirection2(shared.ray.angle));
        assert.ok(close(dot(inPlane, cross(shared.plane.axisX, shared.plane.axisY)), 0));
        // Moving the ray again in the stepper makes the camera follow it, in the same plane.
        const plane = shared.plane;
        shared.moveRay({ ...shared.ray, angle: shared.ray.angle + 0.1 });
        assert.equal(shared.pickedPixel, null);
        assert.deepEqual(shared.plane, plane);
        assert.deepEqual(shared.camera.forward, shared.ray3.rd);
    });
});

describe('viridis, the step-cost colour map', () => {
    test('its twin matches the published map at both ends and the middle', () => {
        const published: [number, [number, number, number]][] = [[0, [0.267, 0.005, 0.329]], [0.5, [0.128, 0.567, 0.551]], [1, [0.993, 0.906, 0.144]]];
        for (const [x, rgb] of published) {
            const got = viridis(x);
            for (let c = 0; c < 3; c++) assert.ok(Math.abs(got[c] - rgb[c]) < 0.02, `viridis(${x}) = ${got}`);
        }
        assert.deepEqual(viridis(-1), viridis(0));
        assert.deepEqual(viridis(2), viridis(1));
    });

    test('its lightness rises monotonically, so more steps always read brighter', () => {
        let previous = -1;
        for (let i = 0; i <= 100; i++) {
            const [r, g, b] = viridis(i / 100);
            const luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
            assert.ok(luma > previous, `lightness falls at ${i / 100}`);
            previous = luma;
        }
    });
});
