// The float64 twins of shaders/light/: the estimated normal against the analytic one, the soft
// shadow in the open and behind an occluder, ambient occlusion on open ground and in a crease.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { ambientOcclusion, calcNormal, softShadow } from '../../lib/light.ts';
import { sdPlane, sdSphere } from '../../lib/sdf.ts';
import { type Vec3, add, dot, length, normalize, scale, sub } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

const UP: Vec3 = [0, 1, 0];
const ground = (p: Vec3) => sdPlane(p, UP, 0);

function randomDirection(random: () => number): Vec3 {
    return normalize<Vec3>([random() - 0.5, random() - 0.5, random() - 0.5]);
}

describe('calcNormal, the tetrahedral estimate', () => {
    const centre: Vec3 = [0.3, -0.2, 0.5];
    const onSphere = (normal: Vec3, radius: number) => add(scale(normal, radius), centre);

    test('equals the analytic normal of a sphere within 1e-3 at t = 1', () => {
        const random = seededRandom(3);
        for (let i = 0; i < 500; i++) {
            const radius = 0.7 + 2 * random();
            const normal = randomDirection(random);
            const estimate = calcNormal((q) => sdSphere(sub(q, centre), radius), onSphere(normal, radius), 1);
            assert.ok(length(sub(estimate, normal)) < 1e-3, `radius ${radius}: ${estimate} vs ${normal}`);
        }
    });

    test('its error is first order in the offset h = 1e-3·t: at most 0.58·h / radius on a sphere', () => {
        // The tetrahedron cancels the even terms of the Taylor series except one: h·(H_yz, H_xz, H_xy).
        const random = seededRandom(4);
        for (let i = 0; i < 500; i++) {
            const radius = 0.2 + 2 * random();
            const t = 0.5 + 20 * random();
            const normal = randomDirection(random);
            const estimate = calcNormal((q) => sdSphere(sub(q, centre), radius), onSphere(normal, radius), t);
            assert.ok(length(sub(estimate, normal)) <= (0.58 * 1e-3 * t) / radius, `radius ${radius}, t ${t}`);
        }
    });

    test('stays accurate far from the origin in float32, because its offset never drops below float32 resolution there', () => {
        // A huge sphere evaluated as float32 would: at |p| = 1e5 a fixed offset of 1e-4 is below the spacing of floats.
        const radius = 1e5;
        const f32 = (q: Vec3) => Math.fround(Math.fround(Math.hypot(...q.map(Math.fround))) - radius);
        const random = seededRandom(5);
        for (let i = 0; i < 100; i++) {
            const normal = randomDirection(random);
            const estimate = calcNormal(f32, scale(normal, radius), 1);
            assert.ok(estimate.every(Number.isFinite), `not finite: ${estimate}`);
            assert.ok(length(sub(estimate, normal)) < 1e-3, `${estimate} vs ${normal}`);
        }
    });

    test('a flat field gives the zero vector, never NaN', () => {
        assert.deepEqual(calcNormal(() => 1, [1, 2, 3], 4), [0, 0, 0]);
    });

    test('is a unit vector on a blend of shapes', () => {
        const blend = (p: Vec3) => Math.min(sdSphere(p, 0.5), ground(sub(p, [0, -0.4, 0])));
        const n = calcNormal(blend, [0.3, -0.4, 0.3], 2);
        assert.ok(Math.abs(length(n) - 1) < 1e-12);
        assert.ok(dot(n, UP) > 0.999, `the ground faces up: ${n}`);
    });
});

describe('softShadow, a march toward the light', () => {
    const occluder: Vec3 = [0, 1.5, 0];
    const scene = (p: Vec3) => Math.min(ground(p), sdSphere(sub(p, occluder), 0.5));

    test('is 1 in open space', () => {
        assert.equal(softShadow(ground, [0, 0.001, 0], UP, 0.02, 10, 8), 1);
        assert.equal(softShadow(scene, [3, 0.001, 0], normalize<Vec3>([0.3, 1, 0.2]), 0.02, 10, 8), 1);
    });

    test('is 0 straight behind an occluder', () => {
        assert.equal(softShadow(scene, [0, 0.001, 0], UP, 0.02, 10, 8), 0);
    });

    test('rises through a penumbra from 0 under the occluder to 1 beside it', () => {
        const values = [0, 0.2, 0.4, 0.5, 0.6, 0.8, 1, 1.6].map((x) => softShadow(scene, [x, 0.001, 0], UP, 0.02, 10, 8));
        for (let i = 1; i < values.length; i++) assert.ok(values[i] >= values[i - 1], `not monotone: ${values}`);
        assert.ok(values.some((v) => v > 0.05 && v < 0.95), `no penumbra: ${values}`);
        assert.equal(values[0], 0);
        assert.equal(values.at(-1), 1);
    });

    test('a larger k gives a harder edge: a narrower penumbra', () => {
        const at = (x: number, k: number) => softShadow(scene, [x, 0.001, 0], UP, 0.02, 10, k);
        assert.ok(at(0.65, 32) > at(0.65, 4), 'just outside the umbra, the hard shadow is lighter');
    });
});

describe('ambientOcclusion', () => {
    test('is 1 on open ground', () => {
        assert.equal(ambientOcclusion(ground, [0.4, 0, -2], UP), 1);
    });

    test('is less in a crease, and less the deeper into it', () => {
        const crease = (p: Vec3) => Math.min(p[1], p[0]);
        const nearWall = ambientOcclusion(crease, [0.05, 0, 0], UP);
        const awayFromWall = ambientOcclusion(crease, [0.3, 0, 0], UP);
        assert.ok(nearWall < 0.8, `near the wall: ${nearWall}`);
        assert.ok(nearWall < awayFromWall, `${nearWall} vs ${awayFromWall}`);
        assert.ok(awayFromWall < 1);
    });
});
