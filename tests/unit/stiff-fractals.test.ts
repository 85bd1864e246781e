// The stiff suite of Level 5's fractal fields in the twin (tests/browser/stiff-fractals.test.ts runs
// it on the GPU): iterations and power at their extremes, the origin and the poles where the
// spherical angles degenerate, a camera inside the sponge, rays grazing the bulb — never a NaN.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { sdMandelbulb, sdMenger } from '../../lib/fractals.ts';
import { raymarch } from '../../lib/march.ts';
import { type FractalView, type Orbit, FRACTALS, fractalField, fractalRay, lipschitzOf, orbitEye } from '../../lib/scenes/fractals.ts';
import type { Vec3 } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

// The origin, the poles (z / r = ±1), the atan branch cut, a point on the bailout sphere, far away.
const AWKWARD: Vec3[] = [[0, 0, 0], [0, 0, 1e-30], [0, 0, 0.7], [0, 0, -0.7], [-0.6, 0, 0], [0, 2, 0], [1e-20, -1e-20, 0], [40, -30, 25]];
const EXTREMES = [[1, 1], [1, 15], [16, 1], [16, 15], [8, 15], [2, 15]] as const;

describe('the fractal fields at their extremes stay finite', () => {
    for (const [power, iterations] of EXTREMES) {
        test(`the Mandelbulb at power ${power}, ${iterations} iteration(s): finite at awkward points and 2000 random ones`, () => {
            const random = seededRandom(power * 31 + iterations);
            const points = [...AWKWARD, ...Array.from({ length: 2000 }, () => [0, 0, 0].map(() => 2.4 * (2 * random() - 1)) as unknown as Vec3)];
            for (const p of points) {
                const f = sdMandelbulb(p, power, iterations);
                assert.ok(Number.isFinite(f), `f(${p}) = ${f}`);
            }
        });
    }

    for (const iterations of [1, 6]) {
        test(`the Menger sponge with ${iterations} fold(s): finite, negative in a corner cube, positive in the central hole`, () => {
            for (const p of AWKWARD) assert.ok(Number.isFinite(sdMenger(p, iterations)), `f(${p})`);
            assert.ok(sdMenger([0.95, 0.95, 0.95], iterations) < 0);
            assert.ok(sdMenger([0, 0, 0], iterations) > 0);
            assert.ok(sdMenger([0, 0, 0.99], iterations) > 0, 'the tunnel through a face is open');
        });
    }
});

const views: [string, FractalView, Orbit][] = [
    ['the bulb at power 1, 1 iteration', { fractal: 'mandelbulb', power: 1, iterations: 1, bounding: true, lipschitz: 2 }, { yaw: 0.6, pitch: 0.45, distance: 2.7 }],
    ['the bulb at power 16, 15 iterations', { fractal: 'mandelbulb', power: 16, iterations: 15, bounding: true, lipschitz: 2 }, { yaw: 0.6, pitch: 0.45, distance: 2.7 }],
    ['the bulb seen from above its pole', { fractal: 'mandelbulb', power: 8, iterations: 8, bounding: false, lipschitz: 1 }, { yaw: 0, pitch: 1.45, distance: 2.7 }],
    ['a camera in the sponge’s tunnel', { fractal: 'menger', power: 8, iterations: 6, bounding: true, lipschitz: 1 }, { yaw: 0, pitch: 0, distance: 0.6 }],
    ['a camera inside the sponge’s solid', { fractal: 'menger', power: 8, iterations: 3, bounding: true, lipschitz: 1 }, { yaw: Math.PI / 4, pitch: 0.6155, distance: 1.65 }],
];

describe('fractal marches at their extremes', () => {
    for (const [name, view, orbit] of views) {
        test(`${name}: every march of a 48 × 24 picture ends finite, within MAX_STEPS`, () => {
            const map = fractalField(view);
            for (let y = 0; y < 24; y++) {
                for (let x = 0; x < 48; x++) {
                    const rd = fractalRay(orbit, [(2 * (x + 0.5) - 48) / 24, (2 * (y + 0.5) - 24) / 24]);
                    const m = raymarch(map, orbitEye(orbit), rd, { ...FRACTALS.march, lipschitz: lipschitzOf(view) });
                    assert.ok(Number.isFinite(m.t) && m.steps <= FRACTALS.march.maxSteps, `pixel (${x}, ${y}): ${JSON.stringify(m)}`);
                }
            }
        });
    }

    test('a camera inside the sponge’s solid sees solid wall: every ray is a hit at t = 0 after one evaluation', () => {
        const [, view, orbit] = views[4];
        const eye = orbitEye(orbit);
        assert.ok(fractalField(view)(eye) < 0, 'the camera stands in the solid corner cube');
        const m = raymarch(fractalField(view), eye, fractalRay(orbit, [0.3, -0.2]), FRACTALS.march);
        assert.deepEqual(m, { t: 0, steps: 1, status: 'hit' });
    });

    test('rays grazing the bulb’s silhouette: the costliest still ends within MAX_STEPS, and some spend many steps', () => {
        const view: FractalView = { fractal: 'mandelbulb', power: 8, iterations: 8, bounding: true, lipschitz: 2 };
        const orbit: Orbit = { yaw: 0.6, pitch: 0.45, distance: 2.7 };
        const map = fractalField(view);
        let most = 0;
        // A sweep across the silhouette's edge on the right of the picture, in steps of a thousandth.
        for (let u = 0.2; u < 0.6; u += 1e-3) {
            const m = raymarch(map, orbitEye(orbit), fractalRay(orbit, [u, 0.05]), { ...FRACTALS.march, lipschitz: 2 });
            assert.ok(Number.isFinite(m.t), `u = ${u}`);
            most = Math.max(most, m.steps);
        }
        assert.ok(most > 40, `the costliest grazing ray took ${most} steps`);
    });
});
