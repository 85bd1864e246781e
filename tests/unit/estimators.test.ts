// The normal and gradient estimators with an explicit offset (lib/light.ts, lib/analysis.ts) and the
// look-at basis (lib/camera.ts) in float64: each estimator's error shrinks at its order as h does,
// the sample counts the pages quote, the needles' orange shares the caption quotes, and lookAt
// agrees with Level 3's pinholeRay.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { calcNormalCentral, calcNormalForward, calcNormalTetrahedral } from '../../lib/light.ts';
import { gradientCentral2, gradientForward2, gradientSimplex2 } from '../../lib/analysis.ts';
import { basisRay, lookAt, pinholeRay } from '../../lib/camera.ts';
import { sdCircle, sdSphere } from '../../lib/sdf.ts';
import { type Vec2, type Vec3, cross, dot, length, normalize, sub } from '../../lib/vec.ts';
import { cellCentre, estimateGradient, summarizeNeedles } from '../../lib/scenes/gradient-needles.ts';

const angle = (a: readonly number[], b: readonly number[]) => Math.acos(Math.min(1, dot(normalize(a), normalize(b))));
const P3: Vec3 = normalize([0.3, 0.8, -0.52]);
const P2: Vec2 = normalize([0.6, -0.8]);

describe('normal estimators in 3D on a unit sphere', () => {
    for (const [name, estimate, order] of [['forward', calcNormalForward, 1], ['central', calcNormalCentral, 2], ['tetrahedral', calcNormalTetrahedral, 1]] as const) {
        test(`${name}: the error falls as h^${order}`, () => {
            const [coarse, fine] = [1e-2, 1e-3].map((h) => angle(estimate((p) => sdSphere(p, 1), P3, h), P3));
            const ratio = coarse / fine;
            assert.ok(ratio > 0.7 * 10 ** order && ratio < 1.4 * 10 ** order, `${name}: ${coarse} → ${fine}`);
        });
    }

    test('each counts its evaluations: forward 4, central 6, tetrahedral 4', () => {
        for (const [estimate, expected] of [[calcNormalForward, 4], [calcNormalCentral, 6], [calcNormalTetrahedral, 4]] as const) {
            let count = 0;
            estimate((p) => (count++, sdSphere(p, 1)), P3, 1e-3);
            assert.equal(count, expected);
        }
    });

    test('a flat field gives the zero vector rather than NaN', () => {
        for (const estimate of [calcNormalForward, calcNormalCentral, calcNormalTetrahedral]) assert.deepEqual(estimate(() => 2, [1, 2, 3], 1e-3), [0, 0, 0]);
    });
});

describe('gradient estimators in 2D on a unit circle', () => {
    const circle = (p: Vec2) => sdCircle(p, 1);
    for (const [name, estimate, order, evaluations] of [['forward', gradientForward2, 1, 3], ['central', gradientCentral2, 2, 4], ['simplex', gradientSimplex2, 1, 3]] as const) {
        test(`${name}: ${evaluations} evaluations, length 1 and the error falling as h^${order}`, () => {
            let count = 0;
            estimate((p) => (count++, circle(p)), P2, 1e-3);
            assert.equal(count, evaluations);
            const [coarse, fine] = [1e-2, 1e-3].map((h) => angle(estimate(circle, P2, h), P2));
            assert.ok(coarse / fine > 0.7 * 10 ** order && coarse / fine < 1.4 * 10 ** order, `${name}: ${coarse} → ${fine}`);
            assert.ok(Math.abs(length(estimate(circle, P2, 1e-3)) - 1) < 1e-3);
        });
    }
});

describe('lookAt', () => {
    test('is a right-handed orthonormal frame whose forward points at the target', () => {
        const eye: Vec3 = [2, 1.5, -3], target: Vec3 = [0.2, 0.3, 0.1];
        const { right, up, forward } = lookAt(eye, target, [0, 1, 0]);
        for (const v of [right, up, forward]) assert.ok(Math.abs(length(v) - 1) < 1e-12);
        for (const [a, b] of [[right, up], [up, forward], [forward, right]]) assert.ok(Math.abs(dot(a, b)) < 1e-12);
        assert.ok(length(sub(forward, normalize(sub(target, eye)))) < 1e-12);
        assert.ok(length(sub(cross(right, forward), up)) < 1e-12 && up[1] > 0);
    });

    test('its rays are pinholeRay\'s for the same forward', () => {
        const eye: Vec3 = [1, 0.4, 2], forward: Vec3 = [-0.5, -0.1, -1];
        const basis = lookAt(eye, [eye[0] + forward[0], eye[1] + forward[1], eye[2] + forward[2]], [0, 1, 0]);
        for (const uv of [[0, 0], [0.7, -0.3], [-1.2, 0.9]] as Vec2[]) {
            assert.ok(length(sub(basisRay(basis, uv, 1.8), pinholeRay(forward, uv, 1.8))) < 1e-12);
        }
    });
});

describe('the gradient needles with central differences, in float64', () => {
    test('as the caption says: all blue at h = 1e-3, the first orange by 0.01, about one in ten at 0.1, more than half at 0.5', () => {
        const orange = (h: number) => {
            const summary = summarizeNeedles((cell) => estimateGradient('central', cellCentre(cell), h), [1024, 512]);
            return (summary.needles - summary.trueLength) / summary.needles;
        };
        assert.equal(orange(1e-3), 0);
        assert.ok(orange(0.01) > 0);
        assert.ok(orange(0.1) > 0.07 && orange(0.1) < 0.13, `${orange(0.1)} at 0.1`);
        assert.ok(orange(0.5) > 0.5, `${orange(0.5)} at 0.5`);
    });
});
