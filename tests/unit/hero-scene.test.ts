// The hero's scene twin: its bounding sphere is a true bound, the field passes to it without a step
// (so the occlusion draws no ring on the floor), and its animation repeats exactly, so wrapping
// time at the period never makes the picture jump.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { HERO, heroMap, heroShapeDistances, heroShapes } from '../../lib/scenes/hero.ts';
import { ambientOcclusion } from '../../lib/light.ts';
import { opSmoothUnion } from '../../lib/ops.ts';
import type { Vec3 } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

describe('the hero scene', () => {
    test('far from the group, the bounding sphere never overestimates the blended shapes', () => {
        const random = seededRandom(17);
        let bounded = 0;
        for (let i = 0; i < 20000; i++) {
            const time = random() * HERO.period;
            const p: Vec3 = [6 * (random() - 0.5), 6 * (random() - 0.5), 6 * (random() - 0.5)];
            const [sphere, torus, box] = heroShapeDistances(time)(p);
            const blend = opSmoothUnion(opSmoothUnion(sphere, torus, HERO.blend), box, HERO.blend);
            const value = heroShapes(time)(p);
            assert.ok(value <= blend + 1e-12, `t ${time}, p ${p}: ${value} > ${blend}`);
            if (value !== blend) bounded++;
        }
        assert.ok(bounded > 5000, `the bound was used only ${bounded} times`);
    });

    test('the field has no step and grows no faster than distance where it passes to the bounding sphere, so the occlusion on the open floor has no step either', () => {
        const shapes = heroShapes(HERO.stillTime);
        const map = heroMap(HERO.stillTime);
        const up: Vec3 = [0, 1, 0];
        let worstField = 0, worstOcclusion = 0;
        // Outward along the floor, and along a line at a tap's height, across the whole passage.
        for (let i = 0; i < 4000; i++) {
            const x = 1.2 + i * 1e-3;
            const [a, b] = [shapes([x, -0.2, 0.3]), shapes([x + 1e-3, -0.2, 0.3])];
            worstField = Math.max(worstField, Math.abs(b - a));
            const floor = (u: number): Vec3 => [u, -HERO.floorHeight, 0.3];
            worstOcclusion = Math.max(worstOcclusion, Math.abs(ambientOcclusion(map, floor(x + 1e-3), up) - ambientOcclusion(map, floor(x), up)));
        }
        assert.ok(worstField <= 1e-3 * (1 + 1e-6), `the field moves by ${worstField} over 1e-3`);
        assert.ok(worstOcclusion < 5e-3, `the occlusion moves by ${worstOcclusion} over 1e-3 of floor`);
    });

    test('the animation repeats exactly after one period', () => {
        const random = seededRandom(29);
        for (let i = 0; i < 500; i++) {
            const time = random() * HERO.period;
            const p: Vec3 = [3 * (random() - 0.5), 2 * (random() - 0.5), 3 * (random() - 0.5)];
            assert.ok(Math.abs(heroMap(time)(p) - heroMap(time + HERO.period)(p)) < 1e-9);
        }
    });

    test('the shapes move: two moments a second apart are different fields', () => {
        const p: Vec3 = [0.5, 0.1, 0.2];
        assert.ok(Math.abs(heroMap(HERO.stillTime)(p) - heroMap(HERO.stillTime + 1)(p)) > 1e-2);
    });
});
