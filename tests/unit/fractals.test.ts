// Level 5's fields in the twin: the ray–sphere quadratic against the analytic roots, the Menger
// sponge a bound, the Mandelbulb's estimate overstating the distance (not a bound), the step factor
// that makes its march agree with a reference march of tiny steps, and the bounding volumes changing no pixel.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { raymarch } from '../../lib/march.ts';
import { realRoots, spherePolynomial } from '../../lib/roots.ts';
import { traceSphere } from '../../lib/trace.ts';
import { type FractalView, type Orbit, FRACTALS, fractalField, lipschitzOf, orbitEye } from '../../lib/scenes/fractals.ts';
import { overestimation, pixelRays, referenceMarches, scoreAgainstReference } from '../../lib/scenes/fractal-reference.ts';
import { type Vec3, normalize } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

const ORBIT: Orbit = { yaw: 0.6, pitch: 0.45, distance: 2.7 };
// Close up and from below, where the power-2 bulb's estimate overstates the most of the views measured.
const CLOSE: Orbit = { yaw: 2.0, pitch: -0.3, distance: 1.9 };
const BULB: FractalView = { fractal: 'mandelbulb', power: 8, iterations: 8, bounding: true, lipschitz: 1.25 };
const SQUARE_BULB: FractalView = { ...BULB, power: 2 };
const SPONGE: FractalView = { fractal: 'menger', power: 8, iterations: 4, bounding: true, lipschitz: 1 };
const [WIDTH, HEIGHT] = [64, 32];

function marchAll(view: FractalView, rays: Vec3[], lipschitz = lipschitzOf(view), orbit = ORBIT) {
    const map = fractalField(view);
    return rays.map((rd) => raymarch(map, orbitEye(orbit), rd, { ...FRACTALS.march, lipschitz }));
}

describe('traceSphere finds the analytic root', () => {
    test('on random rays from outside, inside and on the sphere it agrees with the quadratic’s first root ≥ tmin', () => {
        const random = seededRandom(5);
        const centre: Vec3 = [0.2, -0.1, 0.3];
        for (let i = 0; i < 2000; i++) {
            const ro: Vec3 = [0, 0, 0].map(() => 3 * (2 * random() - 1)) as unknown as Vec3;
            const rd = normalize<Vec3>([0, 0, 0].map(() => 2 * random() - 1) as unknown as Vec3);
            const tmin = random() < 0.5 ? 0 : random();
            const expected = realRoots(spherePolynomial(ro, rd, centre, 0.8), tmin, 100)[0] ?? null;
            const t = traceSphere(ro, rd, centre, 0.8, tmin);
            if (expected === null) assert.ok(t === -1 || t >= tmin, `ray ${i}: ${t}`);
            else assert.ok(Math.abs(t - expected) < 1e-9, `ray ${i}: ${t} against ${expected}`);
        }
    });
});

describe('the fractal fields against a reference march of tiny steps', () => {
    const rays = pixelRays(ORBIT, WIDTH, HEIGHT);
    const bulbReference = referenceMarches(BULB, ORBIT, rays);
    const spongeReference = referenceMarches(SPONGE, ORBIT, rays);

    test('the Menger sponge is a bound: its value never exceeds the room the reference proves along a ray', () => {
        const { samples, worstRatio } = overestimation(SPONGE, ORBIT, rays, spongeReference);
        assert.ok(samples > 10_000, `${samples} samples`);
        assert.ok(worstRatio <= 1 + 1e-9, `f / (t_ref − t) reaches ${worstRatio}`);
    });

    test('the Mandelbulb’s estimate is not a bound: it overstates the room along some rays, by more than half close up at power 2', () => {
        const atDefault = overestimation(BULB, ORBIT, rays, bulbReference);
        assert.ok(atDefault.samples > 5000, `${atDefault.samples} samples`);
        assert.ok(atDefault.share > 0 && atDefault.worstRatio > 1.1, JSON.stringify(atDefault));
        const closeRays = pixelRays(CLOSE, WIDTH, HEIGHT);
        const close = overestimation(SQUARE_BULB, CLOSE, closeRays, referenceMarches(SQUARE_BULB, CLOSE, closeRays));
        assert.ok(close.worstRatio > 1.5, JSON.stringify(close));
    });

    test('at the default view f / 1.25 (the widget’s default) misses nothing the reference hits', () => {
        const report = scoreAgainstReference(marchAll(BULB, rays), bulbReference);
        assert.ok(report.referenceHits > 0.15 * rays.length, JSON.stringify(report));
        assert.equal(report.misses + report.tunnelled, 0, JSON.stringify(report));
    });

    test('close up at power 2, f / 1 misses pixels the reference hits and f / 2.5 misses none', () => {
        const closeRays = pixelRays(CLOSE, WIDTH, HEIGHT);
        const reference = referenceMarches(SQUARE_BULB, CLOSE, closeRays);
        const trusting = scoreAgainstReference(marchAll(SQUARE_BULB, closeRays, 1, CLOSE), reference);
        const safe = scoreAgainstReference(marchAll(SQUARE_BULB, closeRays, 2.5, CLOSE), reference);
        assert.ok(trusting.misses + trusting.tunnelled > 0, JSON.stringify(trusting));
        assert.equal(safe.misses + safe.tunnelled, 0, JSON.stringify(safe));
    });

    test('the Menger sponge marched at f / 1 misses nothing the reference hits', () => {
        const report = scoreAgainstReference(marchAll(SPONGE, rays), spongeReference);
        assert.ok(report.referenceHits > 0.2 * rays.length, JSON.stringify(report));
        assert.equal(report.misses + report.tunnelled, 0, JSON.stringify(report));
    });

    // Outside its cube the folded sponge's value already is the cube's distance, so there the
    // volume saves the folds' cost per evaluation (see bench/WORLDS.md), not evaluations.
    for (const [view, saving] of [[BULB, 0.9], [SPONGE, 1.01]] as const) {
        test(`the ${view.fractal}’s bounding volume changes no pixel, and its evaluations are at most ${saving} × those without`, () => {
            const bounded = marchAll(view, rays);
            const unbounded = marchAll({ ...view, bounding: false }, rays);
            const sum = (marches: { steps: number }[]) => marches.reduce((s, m) => s + m.steps, 0);
            bounded.forEach((m, i) => {
                assert.equal(m.status, unbounded[i].status, `ray ${i}`);
                // Both land in the surface band f ≤ ε·t, from different last steps.
                if (m.status === 'hit') assert.ok(Math.abs(m.t - unbounded[i].t) < 1e-2 * m.t, `ray ${i}: ${m.t} against ${unbounded[i].t}`);
            });
            assert.ok(sum(bounded) <= saving * sum(unbounded), `${sum(bounded)} against ${sum(unbounded)} evaluations`);
        });
    }
});
