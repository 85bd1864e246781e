// The hero's scene twin: its bounding sphere is a true bound, and its animation repeats exactly,
// so wrapping time at the period never makes the picture jump.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { HERO, heroMap, heroShapeDistances, heroShapes } from '../../lib/scenes/hero.ts';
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
