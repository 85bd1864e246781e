// The float64 twins of the renderer's stages: Lambert's law, the hard shadow, the two penumbras
// (the improved one never lighter than the classic, and on the hero's floor no smoother), the
// look-at frame and field of view, fog and gamma, and the probe's closest approach.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { hardShadow, lambert, softShadow, softShadowImproved } from '../../lib/light.ts';
import { cameraBasis, fieldOfView, lookAt, pinholeRay } from '../../lib/camera.ts';
import { background, fog, gammaEncode, toneMap } from '../../lib/render/shading.ts';
import { probePixel, probePlane } from '../../lib/render/probe.ts';
import { HERO, heroMap } from '../../lib/scenes/hero.ts';
import { planeCoordinates } from '../../lib/scenes/blob.ts';
import { sdPlane, sdSphere } from '../../lib/sdf.ts';
import { type Vec3, cross, dot, length, normalize, sub } from '../../lib/vec.ts';

const UP: Vec3 = [0, 1, 0];
// A ball of radius 0.5 at height 1.5 above the ground y = 0: the sun straight up is behind it.
const scene = (p: Vec3) => Math.min(sdPlane(p, UP, 0), sdSphere(sub(p, [0, 1.5, 0]), 0.5));

describe('light twins', () => {
    test('Lambert is the cosine of the angle to the light, and 0 facing away', () => {
        const l = normalize<Vec3>([0, 1, 1]);
        assert.ok(Math.abs(lambert(UP, l) - Math.SQRT1_2) < 1e-12);
        assert.equal(lambert([0, -1, 0], l), 0);
    });

    test('the hard shadow is 0 under the ball and 1 beside it', () => {
        assert.equal(hardShadow(scene, [0, 1e-3, 0], UP, 0.02, 4), 0);
        assert.equal(hardShadow(scene, [2, 1e-3, 0], UP, 0.02, 4), 1);
    });

    test('too few steps let the hard shadow miss the ball', () => {
        assert.equal(hardShadow(scene, [0, 1e-3, 0], UP, 0.02, 4, 2), 1);
    });

    for (const [name, soft] of [['classic', softShadow], ['improved', softShadowImproved]] as const) {
        test(`${name} penumbra: dark under the ball, lit far away, in between near its shadow's edge, harder with larger k`, () => {
            assert.equal(soft(scene, [0, 1e-3, 0], UP, 0.02, 4, 10), 0);
            assert.ok(soft(scene, [3, 1e-3, 0], UP, 0.02, 4, 10) > 0.99);
            const edge: Vec3 = [0.62, 1e-3, 0];
            const mid = soft(scene, edge, UP, 0.02, 4, 4);
            assert.ok(mid > 0.05 && mid < 0.95, `${mid}`);
            assert.ok(soft(scene, edge, UP, 0.02, 4, 64) > mid);
        });
    }

    test('the improved penumbra is no lighter than the classic one: its closest approach lies between samples', () => {
        for (let x = 0.5; x < 1.2; x += 0.01) {
            const p: Vec3 = [x, 1e-3, 0];
            assert.ok(softShadowImproved(scene, p, UP, 0.02, 4, 8) <= softShadow(scene, p, UP, 0.02, 4, 8) + 1e-9, `x = ${x}`);
        }
    });

    test('on the hero\'s floor the improved penumbra is no smoother: across the penumbrae it reverses more often than the classic', () => {
        const map = heroMap(HERO.stillTime);
        const reversals = (soft: typeof softShadow, z: number) => {
            const values: number[] = [];
            for (let i = 0; i <= 3000; i++) {
                const x = -3 + (6 * i) / 3000;
                let y = 2; // down to the floor, as a march from above would find it
                for (let j = 0; j < 200 && map([x, y, z]) > 1e-5; j++) y -= map([x, y, z]);
                values.push(soft(map, [x, y + 0.01, z], HERO.sunDirection, HERO.shadow.tmin, HERO.shadow.tmax, HERO.shadow.k));
            }
            let count = 0;
            for (let i = 1; i < values.length - 1; i++) {
                const inPenumbra = values[i] > 0.02 && values[i] < 0.98;
                if (inPenumbra && (values[i] - values[i - 1]) * (values[i + 1] - values[i]) < -1e-9) count++;
            }
            return count;
        };
        const lines = [-0.5, 0, 0.5];
        const classic = lines.map((z) => reversals(softShadow, z));
        const improved = lines.map((z) => reversals(softShadowImproved, z));
        const total = (counts: number[]) => counts.reduce((a, b) => a + b, 0);
        // What levels/4-light.html says: 1 reversal against 23 on the worst line (z = −0.5).
        assert.deepEqual([classic[0], improved[0]], [1, 23], `classic ${classic}, improved ${improved}`);
        assert.ok(total(improved) > total(classic), `classic ${classic}, improved ${improved}`);
    });

    test('the look-at frame is orthonormal, right-handed and looks at the target; the field of view is 2·atan(1/f)', () => {
        const { right: u, up: v, forward: w } = lookAt(HERO.eye, HERO.target);
        for (const a of [u, v, w]) assert.ok(Math.abs(length(a) - 1) < 1e-12);
        assert.ok(Math.abs(dot(u, v)) < 1e-12 && Math.abs(dot(u, w)) < 1e-12 && Math.abs(dot(v, w)) < 1e-12);
        assert.ok(length(sub(cross(u, v), [-w[0], -w[1], -w[2]])) < 1e-12, 'u × v points back at the eye');
        assert.ok(v[1] > 0, 'up on the screen is up in the world');
        assert.deepEqual(cameraBasis(sub(HERO.target, HERO.eye)), { u, v, w });
        assert.ok(length(sub(pinholeRay(sub(HERO.target, HERO.eye), [0, 0], HERO.focal), w)) < 1e-12);
        assert.ok(Math.abs(fieldOfView(1) - Math.PI / 2) < 1e-12);
        assert.ok(Math.abs((fieldOfView(HERO.focal) * 180) / Math.PI - 47.0) < 0.5);
    });

    test('fog leaves near colours alone and sinks far ones into the sky; gamma maps 0 to 0 and lifts the middle; the tone map bends bright light below 1', () => {
        const rd = normalize<Vec3>([0, 0.1, -1]);
        assert.deepEqual(fog([0.5, 0.5, 0.5], rd, 3, HERO.fogStart), [0.5, 0.5, 0.5]);
        const far = fog([0.5, 0.5, 0.5], rd, 20, HERO.fogStart);
        background(rd).forEach((c, i) => assert.ok(Math.abs(far[i] - c) < 1e-6));
        assert.deepEqual(gammaEncode([0, 0, 0]), [0, 0, 0]);
        const [mid] = gammaEncode([0.2, 0.2, 0.2]);
        assert.ok(mid > 0.2 && mid < 1);
        assert.deepEqual(gammaEncode([3, 1, 0.5]).slice(0, 2), [1, 1], 'light past 1 is clipped');
        const [dim, , bright] = toneMap([0.05, 0, 3]);
        assert.ok(dim > 0.05 && bright < 1);
    });

    test('the probe\'s marches lie in its slice plane, and its closest approach is the smallest d/t of the shadow march', () => {
        const knobs = { stages: new Set(['softShadow', 'occlusion'] as const), penumbra: 'classic' as const, k: 10, shadowSteps: 48, shadowOffset: 1 };
        const probe = probePixel([500.5, 120.5], [850, 426], knobs);
        assert.equal(probe.march.status, 'hit');
        const plane = probePlane(probe);
        assert.ok(Math.abs(dot(cross(plane.axisX, plane.axisY), HERO.sunDirection)) < 1e-12);
        assert.ok(Math.abs(planeCoordinates(plane, probe.hit!.p)[1]) < 1e-9);
        const shadow = probe.hit!.shadow!;
        const smallest = Math.min(...shadow.visits.map((v) => v.d / v.t));
        assert.equal(shadow.closest!.ratio, smallest);
        const map = heroMap(HERO.stillTime);
        assert.ok(shadow.visits.every((v) => Math.abs(map([0, 0, 0].map((_, i) => shadow.origin[i] + v.t * HERO.sunDirection[i]) as unknown as Vec3) - v.d) < 1e-12));
        assert.ok(probe.hit!.occlusion! > 0 && probe.hit!.occlusion! <= 1);
    });
});
