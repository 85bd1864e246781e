// The 3D primitives' twins against distances worked out by hand.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { sdBox, sdPlane, sdTorus } from '../../lib/sdf.ts';

describe('3D primitives', () => {
    test('sdPlane is the signed height above the plane', () => {
        assert.equal(sdPlane([3, 2, -1], [0, 1, 0], 1), 3);
        assert.equal(sdPlane([3, -2, -1], [0, 1, 0], 1), -1);
        assert.ok(Math.abs(sdPlane([1, 1, 0], [Math.SQRT1_2, Math.SQRT1_2, 0], 0) - Math.SQRT2) < 1e-15);
    });

    test('sdTorus is −r on the tube\'s core circle, 0 on its skin, R − r at the centre', () => {
        assert.ok(Math.abs(sdTorus([0, 0, 0.8], 0.8, 0.25) + 0.25) < 1e-15);
        assert.ok(Math.abs(sdTorus([0.8 * Math.SQRT1_2, 0.25, 0.8 * Math.SQRT1_2], 0.8, 0.25)) < 1e-15);
        assert.ok(Math.abs(sdTorus([0, 0, 0], 0.8, 0.25) - 0.55) < 1e-15);
    });

    test('sdBox is exact outside (to a face, an edge, a corner) and inside', () => {
        const b = [0.5, 0.3, 0.4] as const;
        assert.ok(Math.abs(sdBox([1.5, 0, 0], b) - 1) < 1e-15);
        assert.ok(Math.abs(sdBox([1.5, 1.3, 0], b) - Math.SQRT2) < 1e-15);
        assert.ok(Math.abs(sdBox([1.5, 1.3, 1.4], b) - Math.sqrt(3)) < 1e-15);
        assert.ok(Math.abs(sdBox([0, 0, 0], b) + 0.3) < 1e-15);
    });
});
