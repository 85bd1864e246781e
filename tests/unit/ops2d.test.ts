// The Boolean, smooth and domain operators of Level 2 and the gradient estimate, against identities
// and analytic values.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { opIntersection, opMirror, opRepeat, opSmoothUnion, opSubtraction, opUnion, opWave, operatorLabels, waveLipschitz } from '../../lib/ops.ts';
import { sdBox2, sdCircle } from '../../lib/sdf.ts';
import { gradientLength2 } from '../../lib/analysis.ts';
import { planePixel, planePoint, planeToPointer, pointerToPlane } from '../../lib/plane.ts';
import { largestGradient, trickField, trickGradient } from '../../lib/scenes/domain-tricks.ts';
import type { Vec2 } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

const close = (actual: number, expected: number, tolerance = 1e-12) =>
    assert.ok(Math.abs(actual - expected) <= tolerance, `${actual} is not ${expected}`);
const random = seededRandom(21);
const randomPoint = (spread = 3): Vec2 => [(random() - 0.5) * spread, (random() - 0.5) * spread];
const circle = (p: Vec2) => sdCircle([p[0] + 0.25, p[1]], 0.5);
const box = (p: Vec2) => sdBox2([p[0] - 0.3, p[1] - 0.1], [0.45, 0.3]);

describe('Boolean operators', () => {
    test('a point is inside the union if inside either, the intersection if inside both, the subtraction if in b and not in a', () => {
        for (let i = 0; i < 2000; i++) {
            const p = randomPoint();
            const a = circle(p), b = box(p);
            assert.equal(opUnion(a, b) < 0, a < 0 || b < 0);
            assert.equal(opIntersection(a, b) < 0, a < 0 && b < 0);
            assert.equal(opSubtraction(a, b) < 0, a > 0 && b < 0);
        }
    });

    test('union and intersection are symmetric and idempotent, and De Morgan links them with subtraction', () => {
        for (let i = 0; i < 500; i++) {
            const a = random() * 4 - 2, b = random() * 4 - 2;
            assert.equal(opUnion(a, b), opUnion(b, a));
            assert.equal(opIntersection(a, b), opIntersection(b, a));
            assert.equal(opUnion(a, a), a);
            assert.equal(opIntersection(a, b), -opUnion(-a, -b));
            assert.equal(opSubtraction(a, b), opIntersection(-a, b));
        }
    });

    test('min is exact outside a union of exact fields: it equals the distance to the nearer shape', () => {
        const circleB = (p: Vec2) => sdCircle([p[0] - 0.6, p[1] - 0.2], 0.3);
        for (let i = 0; i < 500; i++) {
            const p = randomPoint();
            const a = circle(p), b = circleB(p);
            if (a <= 0 || b <= 0) continue;
            const nearest = Math.min(Math.hypot(p[0] + 0.25, p[1]) - 0.5, Math.hypot(p[0] - 0.6, p[1] - 0.2) - 0.3);
            close(opUnion(a, b), nearest, 1e-12);
        }
    });

    test('the smooth union lies between min(a, b) − k/4 and min(a, b), and equals min where |a − b| ≥ k', () => {
        for (let i = 0; i < 2000; i++) {
            const a = random() * 2 - 1, b = random() * 2 - 1, k = 0.01 + random();
            const blended = opSmoothUnion(a, b, k);
            assert.ok(blended <= Math.min(a, b));
            assert.ok(blended >= Math.min(a, b) - k / 4 - 1e-15);
            if (Math.abs(a - b) >= k) assert.equal(blended, Math.min(a, b));
        }
        close(opSmoothUnion(0.2, 0.2, 0.4), 0.1);
    });
});

describe('domain operators', () => {
    test('opRepeat is periodic, stays inside its centred cell, and leaves the centre cell alone', () => {
        const period: Vec2 = [0.8, 0.5];
        for (let i = 0; i < 1000; i++) {
            const p = randomPoint(10);
            const q = opRepeat(p, period);
            assert.ok(q[0] >= -0.4 && q[0] < 0.4 && q[1] >= -0.25 && q[1] < 0.25, `(${q}) left its cell`);
            const n = Math.round((random() - 0.5) * 20), m = Math.round((random() - 0.5) * 20);
            const shifted = opRepeat([p[0] + n * period[0], p[1] + m * period[1]], period);
            close(shifted[0], q[0], 1e-9);
            close(shifted[1], q[1], 1e-9);
        }
        const inside = opRepeat([0.1, -0.2], period);
        close(inside[0], 0.1, 1e-15);
        close(inside[1], -0.2, 1e-15);
        close(opRepeat([-0.5, 0], period)[0], 0.3, 1e-12);
    });

    test('opMirror makes every field symmetric about the y axis and leaves the right half alone', () => {
        for (let i = 0; i < 500; i++) {
            const [x, y] = randomPoint();
            assert.deepEqual(opMirror([-x, y]), opMirror([x, y]));
            if (x >= 0) assert.deepEqual(opMirror([x, y]), [x, y]);
        }
    });

    test("opWave's Lipschitz constant is the golden ratio for a·ω = 1, tight for some field, never exceeded by its example", () => {
        close(waveLipschitz(0.25, 4), (1 + Math.sqrt(5)) / 2);
        close(waveLipschitz(0, 4), 1);
        // A linear field q ↦ n·q through the wave, where it is steepest (x = 0), for every direction n.
        let steepest = 0;
        for (let i = 0; i < 3600; i++) {
            const n: Vec2 = [Math.cos((2 * Math.PI * i) / 3600), Math.sin((2 * Math.PI * i) / 3600)];
            const field = (p: Vec2) => { const q = opWave(p, 0.25, 4); return n[0] * q[0] + n[1] * q[1]; };
            steepest = Math.max(steepest, gradientLength2(field, [0, 0.1], 1e-6));
        }
        close(steepest, waveLipschitz(0.25, 4), 1e-5);
        const label = operatorLabels.opWave;
        assert.equal(label.kind, 'not-a-bound');
        let exampleSteepest = 0;
        for (let x = -1.5; x <= 1.5; x += 0.005) {
            for (const y of [-0.4, -0.2, 0.2, 0.4]) exampleSteepest = Math.max(exampleSteepest, gradientLength2((q) => label.example(q), [x, y + 0.25 * Math.sin(4 * x)], 1e-6));
        }
        assert.ok(exampleSteepest <= label.lipschitz * (1 + 1e-6), `slope ${exampleSteepest} beyond L = ${label.lipschitz}`);
        assert.ok(exampleSteepest > 1.3, `slope ${exampleSteepest}: the example does not show the stretch`);
        assert.deepEqual(opWave([0, 0.3], 0.25, 4), [0, 0.3]);
    });

    test('repetition is exact for a centred circle and jumps at the cell border for a shifted one', () => {
        const centred = trickField({ trick: 'repeat', shift: 0, offset: 0, amplitude: 0, divideByL: false });
        for (let i = 0; i < 300; i++) {
            const p = randomPoint(4);
            let nearest = Infinity;
            for (let n = -4; n <= 4; n++) for (let m = -4; m <= 4; m++) nearest = Math.min(nearest, Math.hypot(p[0] - 0.8 * n, p[1] - 0.8 * m) - 0.22);
            close(centred(p), nearest, 1e-9);
        }
        const shifted = trickField({ trick: 'repeat', shift: 0.2, offset: 0, amplitude: 0, divideByL: false });
        assert.ok(Math.abs(shifted([0.4 - 1e-9, 0]) - shifted([0.4 + 1e-9, 0])) > 0.3);
        assert.ok(largestGradient({ trick: 'repeat', shift: 0.2, offset: 0, amplitude: 0, divideByL: false }) > 5);
        assert.ok(largestGradient({ trick: 'repeat', shift: 0, offset: 0, amplitude: 0, divideByL: false }) < 1.001);
    });

    test('dividing the waved field by L brings its largest slope back to 1', () => {
        const broken = largestGradient({ trick: 'wave', shift: 0, offset: 0, amplitude: 0.3, divideByL: false });
        const repaired = largestGradient({ trick: 'wave', shift: 0, offset: 0, amplitude: 0.3, divideByL: true });
        assert.ok(broken > 1.5, `largest slope ${broken}`);
        assert.ok(repaired <= 1.0001 && repaired > 0.95, `largest slope ${repaired}`);
    });

    test('the readout\'s largest gradient is the largest of the gradient view\'s pixels', () => {
        const resolution: Vec2 = [37, 19];
        for (const s of [
            { trick: 'repeat', shift: 0.2, offset: 0, amplitude: 0, divideByL: false },
            { trick: 'mirror', shift: 0, offset: -0.3, amplitude: 0, divideByL: false },
            { trick: 'wave', shift: 0, offset: 0, amplitude: 0.4, divideByL: false },
        ] as const) {
            let pixelwise = 0;
            for (let y = 0; y < resolution[1]; y++) {
                for (let x = 0; x < resolution[0]; x++) pixelwise = Math.max(pixelwise, trickGradient(s, [x + 0.5, y + 0.5], resolution));
            }
            close(largestGradient(s, resolution), pixelwise, 1e-9 * pixelwise);
        }
    });
});

describe('gradient length and the plane mapping', () => {
    test('gradientLength2 is 1 for a distance, 2 for twice one, 5 for 3x + 4y', () => {
        for (let i = 0; i < 100; i++) {
            const p = randomPoint();
            if (Math.hypot(p[0], p[1]) < 0.05) continue;
            close(gradientLength2((q) => sdCircle(q, 0.5), p, 1e-5), 1, 1e-6);
            close(gradientLength2((q) => 2 * sdCircle(q, 0.5), p, 1e-5), 2, 2e-6);
        }
        close(gradientLength2((q) => 3 * q[0] + 4 * q[1], [0.3, -0.7], 0.01), 5, 1e-12);
    });

    test('planePoint puts the origin at the centre, y up, the height spanning ±halfHeight', () => {
        assert.deepEqual(planePoint([100, 50], [200, 100], 1.2), [0, 0]);
        assert.deepEqual(planePoint([100, 100], [200, 100], 1.2), [0, 1.2]);
        assert.deepEqual(planePoint([0, 0], [200, 100], 1.2), [-2.4, -1.2]);
        close(planePixel([200, 100], 1.2), 0.024);
    });

    test('a pointer maps to the same field point at any devicePixelRatio, and planeToPointer inverts it', () => {
        const css: Vec2 = [640, 320];
        for (let i = 0; i < 200; i++) {
            const offset: Vec2 = [random() * css[0], random() * css[1]];
            const ratio = [1, 1.5, 2, 3][i % 4];
            const atRatio = pointerToPlane(offset, css, [css[0] * ratio, css[1] * ratio], 1.2);
            const atOne = pointerToPlane(offset, css, css, 1.2);
            close(atRatio[0], atOne[0], 1e-12);
            close(atRatio[1], atOne[1], 1e-12);
            const back = planeToPointer(atRatio, css, 1.2);
            close(back[0], offset[0], 1e-9);
            close(back[1], offset[1], 1e-9);
        }
        assert.deepEqual(pointerToPlane([0, 0], css, [1280, 640], 1.2), [-2.4, 1.2]);
    });
});
