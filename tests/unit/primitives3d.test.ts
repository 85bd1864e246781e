// The 3D primitives' twins against distances worked out by hand, and every labelled field's
// Lipschitz claim sampled on random pairs of points.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { primitiveLabels, sdBox, sdPlane, sdTorus } from '../../lib/sdf.ts';
import { operatorLabels } from '../../lib/ops.ts';
import type { Vec } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

describe('3D primitives', () => {
    test('sdPlane is the signed height above the plane', () => {
        assert.equal(sdPlane([3, 2, -1], [0, 1, 0], 1), 3);
        assert.equal(sdPlane([3, -2, -1], [0, 1, 0], 1), -1);
        assert.ok(Math.abs(sdPlane([1, 1, 0], [Math.SQRT1_2, Math.SQRT1_2, 0], 0) - Math.SQRT2) < 1e-15);
    });

    test('sdTorus is −r on the tube\'s core circle, 0 on its skin, R − r at the centre', () => {
        const t = [0.8, 0.25] as const;
        assert.ok(Math.abs(sdTorus([0, 0, 0.8], t) + 0.25) < 1e-15);
        assert.ok(Math.abs(sdTorus([0.8 * Math.SQRT1_2, 0.25, 0.8 * Math.SQRT1_2], t)) < 1e-15);
        assert.ok(Math.abs(sdTorus([0, 0, 0], t) - 0.55) < 1e-15);
    });

    test('sdBox is exact outside (to a face, an edge, a corner) and inside', () => {
        const b = [0.5, 0.3, 0.4] as const;
        assert.ok(Math.abs(sdBox([1.5, 0, 0], b) - 1) < 1e-15);
        assert.ok(Math.abs(sdBox([1.5, 1.3, 0], b) - Math.SQRT2) < 1e-15);
        assert.ok(Math.abs(sdBox([1.5, 1.3, 1.4], b) - Math.sqrt(3)) < 1e-15);
        assert.ok(Math.abs(sdBox([0, 0, 0], b) + 0.3) < 1e-15);
    });
});

describe('every labelled field keeps its Lipschitz promise', () => {
    for (const [name, label] of Object.entries({ ...primitiveLabels, ...operatorLabels })) {
        test(`${name}: |f(p) − f(q)| ≤ ${label.lipschitz}·|p − q|`, () => {
            const random = seededRandom(name.length * 97);
            const point = (): Vec => Array.from({ length: label.dims }, () => 3 * (random() - 0.5));
            for (let i = 0; i < 4000; i++) {
                const p = point();
                const q = random() < 0.5 ? point() : p.map((x) => x + 0.01 * (random() - 0.5));
                const gap = Math.hypot(...p.map((x, j) => x - q[j]));
                assert.ok(Math.abs(label.example(p) - label.example(q)) <= label.lipschitz * gap + 1e-12, `${p} ${q}`);
            }
        });
    }
});
