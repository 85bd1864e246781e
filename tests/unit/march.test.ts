import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { raymarch, type MarchOptions } from '../../lib/march.ts';
import { firstRoot } from '../../lib/roots.ts';
import { REFERENCE_SCENES, cameraRays } from '../../lib/scenes/reference.ts';
import { sdSphere } from '../../lib/sdf.ts';
import { type Vec3, along, dot, normalize, sub } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

const DEFAULTS: MarchOptions = { maxSteps: 256, epsilon: 1e-4, far: 50 };
const unitSphere = (p: Vec3) => sdSphere(p, 1);

/** The analytic first root of |ro + t·rd| = r, or null when the ray misses. */
function sphereRoot(ro: Vec3, rd: Vec3, r: number): number | null {
    const b = dot(ro, rd);
    const c = dot(ro, ro) - r * r;
    const discriminant = b * b - c;
    if (discriminant < 0) return null;
    const t = -b - Math.sqrt(discriminant);
    return t >= 0 ? t : null;
}

function randomRay(random: () => number): { ro: Vec3; rd: Vec3 } {
    const direction = normalize<Vec3>([random() - 0.5, random() - 0.5, random() - 0.5]);
    const ro: Vec3 = [direction[0] * 4, direction[1] * 4, direction[2] * 4];
    const target: Vec3 = [(random() - 0.5) * 2.6, (random() - 0.5) * 2.6, (random() - 0.5) * 2.6];
    return { ro, rd: normalize(sub(target, ro)) };
}

describe('raymarch, the float64 twin', () => {
    test('lands on the analytic ray–sphere root, never past it', () => {
        const random = seededRandom(7);
        let hits = 0;
        for (let i = 0; i < 2000; i++) {
            const { ro, rd } = randomRay(random);
            const root = sphereRoot(ro, rd, 1);
            if (root === null) continue;
            const cosine = -dot(normalize(along(ro, rd, root)), rd);
            if (cosine < 0.05) continue; // grazing rays are checked below
            const result = raymarch(unitSphere, ro, rd, DEFAULTS);
            assert.equal(result.status, 'hit');
            assert.ok(result.t <= root + 1e-12, `overshot: t ${result.t} > root ${root}`);
            assert.ok(root - result.t <= (DEFAULTS.epsilon * result.t) / cosine + 1e-12, `short by ${root - result.t}`);
            hits++;
        }
        assert.ok(hits > 500, `only ${hits} hitting rays were drawn`);
    });

    test('misses every ray whose clearance from the sphere exceeds the epsilon band', () => {
        const random = seededRandom(11);
        let misses = 0;
        for (let i = 0; i < 2000; i++) {
            const { ro, rd } = randomRay(random);
            const closest = Math.sqrt(Math.max(0, dot(ro, ro) - dot(ro, rd) ** 2));
            if (closest < 1 + 2 * DEFAULTS.epsilon * DEFAULTS.far) continue;
            assert.equal(raymarch(unitSphere, ro, rd, DEFAULTS).status, 'miss');
            misses++;
        }
        assert.ok(misses > 500);
    });

    test('a grazing ray costs far more steps than a head-on one', () => {
        const headOn = raymarch(unitSphere, [-4, 0, 0], [1, 0, 0], DEFAULTS);
        const grazing = raymarch(unitSphere, [-4, 0.999, 0], [1, 0, 0], DEFAULTS);
        assert.equal(headOn.status, 'hit');
        assert.equal(grazing.status, 'hit');
        assert.ok(headOn.steps <= 3, `head-on took ${headOn.steps} steps`);
        assert.ok(grazing.steps >= 10 * headOn.steps, `grazing took ${grazing.steps} steps`);
    });

    test('always terminates within maxSteps, and an exhausted march is out-of-steps, never a hit', () => {
        for (const maxSteps of [0, 1, 2, 5]) {
            const result = raymarch(unitSphere, [-4, 0.9999, 0], [1, 0, 0], { ...DEFAULTS, maxSteps });
            assert.equal(result.status, 'out-of-steps');
            assert.equal(result.steps, maxSteps);
            assert.ok(Number.isFinite(result.t) && result.t >= 0);
        }
    });

    test('visits each evaluation in order; a hit is one sphere step past the last sample', () => {
        const seen: [number, number][] = [];
        const result = raymarch(unitSphere, [-4, 0.5, 0], [1, 0, 0], DEFAULTS, (t, d) => seen.push([t, d]));
        assert.equal(seen.length, result.steps);
        assert.equal(seen[0][0], 0);
        for (let i = 1; i < seen.length; i++) assert.equal(seen[i][0], seen[i - 1][0] + seen[i - 1][1]);
        assert.equal(result.t, seen.at(-1)![0] + seen.at(-1)![1]);
    });

    test('on every reference scene a hit lands no further than the analytic root, and nearer to it than its last sample', () => {
        for (const scene of REFERENCE_SCENES) {
            let hits = 0;
            for (const { ro, rd } of cameraRays(scene, 96, 64).rays) {
                const root = firstRoot(scene.polynomials(ro, rd), scene.far);
                const seen: number[] = [];
                const result = raymarch(scene.map, ro, rd, { ...DEFAULTS, epsilon: 1e-3, far: scene.far }, (t) => seen.push(t));
                if (result.status !== 'hit' || root === null) continue;
                assert.ok(result.t <= root * (1 + 1e-12), `${scene.name}: t ${result.t} past the root ${root}`);
                assert.ok(root - result.t <= root - seen.at(-1)!, `${scene.name}: t ${result.t} no nearer than ${seen.at(-1)}`);
                hits++;
            }
            assert.ok(hits > 100, `${scene.name}: only ${hits} hits`);
        }
    });

    test('a camera inside the surface is a hit at t = 0 after one evaluation', () => {
        assert.deepEqual(raymarch(unitSphere, [0.2, 0, 0], [1, 0, 0], DEFAULTS), { t: 0, steps: 1, status: 'hit' });
    });

    test('a zero or non-finite direction is a miss at t = 0, never NaN', () => {
        for (const rd of [[0, 0, 0], [Number.NaN, 0, 0], [Number.POSITIVE_INFINITY, 0, 0]] as Vec3[]) {
            assert.deepEqual(raymarch(unitSphere, [-4, 0, 0], rd, DEFAULTS), { t: 0, steps: 0, status: 'miss' });
        }
    });

    test('a direction too short for float32 is a miss, as on the GPU: 1e-20 squares to a subnormal the GPU flushes to 0', () => {
        assert.deepEqual(raymarch(unitSphere, [-4, 0, 0], [1e-20, 0, 0], DEFAULTS), { t: 0, steps: 0, status: 'miss' });
        assert.deepEqual(raymarch(unitSphere, [-4, 0, 0], [0, 3e-20, 4e-20], DEFAULTS), { t: 0, steps: 0, status: 'miss' });
        // 1e-18 squares to a normal float32: that direction is marched (and the ray creeps until it passes the far limit).
        const short = raymarch(unitSphere, [-4, 0, 0], [1e-18, 0, 0], DEFAULTS);
        assert.ok(short.steps > 0, JSON.stringify(short));
    });

    test('a NaN field ends the march as a miss at a finite t', () => {
        const result = raymarch((p: Vec3) => (p[0] > -2 ? Number.NaN : -2 - p[0] + 0.5), [-4, 0, 0], [1, 0, 0], DEFAULTS);
        assert.equal(result.status, 'miss');
        assert.ok(Number.isFinite(result.t));
    });

    test('epsilon 0 still converges: the threshold never drops below float32 resolution at t', () => {
        const result = raymarch(unitSphere, [-4, 0.3, 0], [1, 0, 0], { ...DEFAULTS, epsilon: 0 });
        assert.equal(result.status, 'hit');
        assert.ok(result.steps < 64, `${result.steps} steps`);
    });

    test('a far limit short of the surface makes the ray a miss', () => {
        assert.equal(raymarch(unitSphere, [-4, 0, 0], [1, 0, 0], { ...DEFAULTS, far: 2.5 }).status, 'miss');
    });

    test('a Lipschitz factor L divides every step by L; a non-positive or non-finite one is ignored', () => {
        const doubled = (p: Vec3) => 2 * sdSphere(p, 1);
        const seen: number[] = [];
        const result = raymarch(doubled, [-4, 0.3, 0], [1, 0, 0], { ...DEFAULTS, lipschitz: 2 }, (_, d) => seen.push(d));
        assert.deepEqual(result, raymarch(unitSphere, [-4, 0.3, 0], [1, 0, 0], DEFAULTS));
        assert.equal(seen[0], sdSphere([-4, 0.3, 0], 1));
        for (const lipschitz of [0, -3, Number.NaN, Number.POSITIVE_INFINITY]) {
            assert.deepEqual(raymarch(unitSphere, [-4, 0.3, 0], [1, 0, 0], { ...DEFAULTS, lipschitz }), raymarch(unitSphere, [-4, 0.3, 0], [1, 0, 0], DEFAULTS));
        }
    });

    test('works the same in 2D', () => {
        const circle = (p: readonly [number, number]) => Math.hypot(p[0], p[1]) - 1;
        const result = raymarch(circle, [-3, 0] as const, [1, 0] as const, DEFAULTS);
        assert.equal(result.status, 'hit');
        assert.ok(Math.abs(result.t - 2) < 1e-3);
    });
});
