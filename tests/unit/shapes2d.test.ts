// The 2D twins of Levels 1–2 against analytic values: primitives at known points, exact fields whose
// safety circle touches the shape, and the cheap ellipse that stays under the true distance.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { primitiveLabels, sdBox2, sdCircle, sdEllipse, sdEquilateralTriangle, sdSegment } from '../../lib/sdf.ts';
import { nearestOnCircle } from '../../lib/scenes/distance-probe.ts';
import type { Vec2 } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

const close = (actual: number, expected: number, tolerance = 1e-12) =>
    assert.ok(Math.abs(actual - expected) <= tolerance, `${actual} is not ${expected}`);

/** The smallest and largest field values on the circle of radius |f(p)| around p, sampled finely. */
function safetyCircle(field: (p: Vec2) => number, p: Vec2, samples = 4096): { sign: number; smallest: number; crossed: boolean } {
    const radius = Math.abs(field(p));
    const sign = Math.sign(field(p));
    let smallest = Infinity;
    let crossed = false;
    for (let i = 0; i < samples; i++) {
        const angle = (2 * Math.PI * i) / samples;
        const value = field([p[0] + radius * Math.cos(angle), p[1] + radius * Math.sin(angle)]);
        smallest = Math.min(smallest, Math.abs(value));
        if (sign * value < -1e-9) crossed = true;
    }
    return { sign, smallest, crossed };
}

describe('2D primitives, the float64 twins', () => {
    test('sdBox2 gives the distance to a side, to a corner, and to the nearer side from inside', () => {
        const half: Vec2 = [0.7, 0.4];
        close(sdBox2([1, 0], half), 0.3);
        close(sdBox2([0, -1.4], half), 1);
        close(sdBox2([1, 0.8], half), 0.5); // off the corner (0.7, 0.4): a 0.3–0.4–0.5 triangle
        close(sdBox2([0, 0], half), -0.4);
        close(sdBox2([0.6, 0], half), -0.1);
        close(sdBox2([0.7, 0.1], half), 0);
    });

    test('sdSegment measures to the nearest point of the segment, ends included, and survives a zero-length one', () => {
        const a: Vec2 = [-1, 0], b: Vec2 = [1, 0];
        close(sdSegment([0.3, 0.5], a, b), 0.5);
        close(sdSegment([2, 0], a, b), 1);
        close(sdSegment([-1.3, -0.4], a, b), 0.5);
        close(sdSegment([0.5, 0], a, b), 0);
        close(sdSegment([0.3, 0.4], [0, 0], [0, 0]), 0.5);
    });

    test('sdEquilateralTriangle is zero at its corners, minus the inradius at its centre, and exact below its base', () => {
        const r = 0.6, k = Math.sqrt(3);
        for (const corner of [[-r, -r / k], [r, -r / k], [0, (2 * r) / k]] as Vec2[]) close(sdEquilateralTriangle(corner, r), 0, 1e-12);
        close(sdEquilateralTriangle([0, 0], r), -r / k, 1e-12);
        close(sdEquilateralTriangle([0.1, -r / k - 0.25], r), 0.25, 1e-12);
        close(sdEquilateralTriangle([0, (2 * r) / k + 0.3], r), 0.3, 1e-12);
    });

    test('the exact primitives: the safety circle of radius |f(p)| touches the shape and never crosses it', () => {
        const random = seededRandom(3);
        for (const name of ['sdCircle', 'sdBox2', 'sdSegment', 'sdEquilateralTriangle']) {
            const label = primitiveLabels[name];
            assert.equal(label.kind, 'exact', name);
            const field = (p: Vec2) => label.example(p);
            for (let i = 0; i < 60; i++) {
                const p: Vec2 = [(random() - 0.5) * 3, (random() - 0.5) * 2.4];
                if (Math.abs(field(p)) < 0.02) continue;
                const circle = safetyCircle(field, p);
                assert.equal(circle.crossed, false, `${name} at (${p}): the circle crosses the shape`);
                assert.ok(circle.smallest < 2e-3 * Math.abs(field(p)) + 1e-6, `${name} at (${p}): the circle stops ${circle.smallest} short`);
            }
        }
    });

    test('sdEllipse is a bound: zero on the ellipse, never crossing, but short of the true distance off the long axis', () => {
        const radii: Vec2 = [1.1, 0.5];
        for (let i = 0; i < 16; i++) {
            const angle = (2 * Math.PI * i) / 16;
            close(sdEllipse([radii[0] * Math.cos(angle), radii[1] * Math.sin(angle)], radii), 0, 1e-12);
        }
        // Straight out from the end of the long axis, the true distance is 0.4; the bound says less.
        const value = sdEllipse([1.5, 0], radii);
        close(value, (1.5 / 1.1 - 1) * 0.5, 1e-12);
        assert.ok(value < 0.4 * 0.5);
        // Off the end of the short axis it is exact.
        close(sdEllipse([0, 0.9], radii), 0.4, 1e-12);
        const random = seededRandom(5);
        for (let i = 0; i < 60; i++) {
            const p: Vec2 = [(random() - 0.5) * 3, (random() - 0.5) * 2.4];
            if (Math.abs(sdEllipse(p, radii)) > 0.01) assert.equal(safetyCircle((q) => sdEllipse(q, radii), p).crossed, false);
        }
    });

    test("the probe's ruler ends at the circle's nearest point, and its length is |f(p)|", () => {
        const random = seededRandom(9);
        for (let i = 0; i < 50; i++) {
            const p: Vec2 = [(random() - 0.5) * 3.4, (random() - 0.5) * 2.2];
            const r = 0.2 + 0.8 * random();
            const foot = nearestOnCircle(p, r);
            close(Math.hypot(foot[0], foot[1]), r, 1e-12);
            const ruler = Math.hypot(p[0] - foot[0], p[1] - foot[1]);
            close(ruler, Math.abs(sdCircle(p, r)), 1e-12);
            for (let j = 0; j < 360; j++) {
                const angle = (2 * Math.PI * j) / 360;
                assert.ok(Math.hypot(p[0] - r * Math.cos(angle), p[1] - r * Math.sin(angle)) >= ruler - 1e-12);
            }
        }
        assert.deepEqual(nearestOnCircle([0, 0], 0.5), [0.5, 0]);
    });
});
