import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { type MarchOptions, type MarchResult, raymarch } from '../../lib/march.ts';
import { raymarchAutoRelaxed, raymarchOverRelaxed } from '../../lib/march-relaxed.ts';
import { firstRoot } from '../../lib/roots.ts';
import { REFERENCE_SCENES, TORUS, cameraRays } from '../../lib/scenes/reference.ts';
import { sdPlane, sdSphere, sdTorus } from '../../lib/sdf.ts';
import type { Vec3 } from '../../lib/vec.ts';

const DEFAULTS: MarchOptions = { maxSteps: 256, epsilon: 1e-4, far: 40 };
const unitSphere = (p: Vec3) => sdSphere(p, 1);

type Marcher = { name: string; march: (map: (p: Vec3) => number, ro: Vec3, rd: Vec3, options: MarchOptions, visit?: (t: number, d: number) => void) => MarchResult };
const MARCHERS: Marcher[] = [
    { name: 'over-relaxed ω = 1.6', march: (map, ro, rd, options, visit) => raymarchOverRelaxed(map, ro, rd, { ...options, omega: 1.6 }, visit) },
    { name: 'over-relaxed ω = 1.9', march: (map, ro, rd, options, visit) => raymarchOverRelaxed(map, ro, rd, { ...options, omega: 1.9 }, visit) },
    { name: 'auto-relaxed', march: raymarchAutoRelaxed },
];

function marchScene(march: Marcher['march'], sceneIndex: number, options: MarchOptions) {
    const scene = REFERENCE_SCENES[sceneIndex];
    const { rays } = cameraRays(scene, 96, 64);
    return rays.map(({ ro, rd }) => ({ result: march(scene.map, ro, rd, { ...options, far: scene.far }), root: firstRoot(scene.polynomials(ro, rd), scene.far) }));
}

describe('relaxed marchers against analytic roots', () => {
    for (const marcher of MARCHERS) {
        for (const [index, scene] of REFERENCE_SCENES.entries()) {
            test(`${marcher.name} on ${scene.name}: no false miss, never past the root`, () => {
                let hits = 0;
                for (const { result, root } of marchScene(marcher.march, index, DEFAULTS)) {
                    if (root === null) continue;
                    assert.notEqual(result.status, 'miss', `a ray with its root at t = ${root} was called a miss`);
                    if (result.status !== 'hit') continue;
                    assert.ok(result.t <= root * (1 + 1e-9) + 1e-12, `landed at ${result.t}, past the root ${root}`);
                    hits++;
                }
                assert.ok(hits > 100, `only ${hits} rays hit`);
            });
        }
    }

    test('auto-relaxation takes fewer evaluations than sphere tracing on sphere + ground plane', () => {
        const mean = (march: Marcher['march']) => {
            const runs = marchScene(march, 1, DEFAULTS);
            return runs.reduce((sum, run) => sum + run.result.steps, 0) / runs.length;
        };
        const plain = mean(raymarch);
        const auto = mean(raymarchAutoRelaxed);
        const over = mean(MARCHERS[0].march);
        assert.ok(auto < 0.9 * plain, `auto-relaxed ${auto} against plain ${plain} evaluations per ray`);
        assert.ok(over < plain, `over-relaxed ${over} against plain ${plain} evaluations per ray`);
    });
});

describe('relaxed marchers keep the library contract', () => {
    test('over-relaxation with ω = 1 is sphere tracing, evaluation for evaluation', () => {
        const scene = REFERENCE_SCENES[1];
        for (const { ro, rd } of cameraRays(scene, 24, 16).rays) {
            assert.deepEqual(raymarchOverRelaxed(scene.map, ro, rd, { ...DEFAULTS, omega: 1 }), raymarch(scene.map, ro, rd, DEFAULTS));
        }
    });

    for (const marcher of MARCHERS) {
        test(`${marcher.name}: a gap between spheres steps back exactly to t_prev + f_prev`, () => {
            // Running parallel to a floor invites long relaxed steps; the wall ahead then rejects one.
            const corridor = (p: Vec3) => Math.min(sdPlane(p, [0, 1, 0], 0), sdPlane(p, [-1, 0, 0], 4));
            const seen: [number, number][] = [];
            const result = marcher.march(corridor, [-4, 0.5, 0], [1, 0, 0], DEFAULTS, (t, d) => seen.push([t, d]));
            assert.equal(result.status, 'hit');
            assert.equal(seen.length, result.steps);
            let backSteps = 0;
            for (let i = 2; i < seen.length; i++) {
                if (seen[i][0] < seen[i - 1][0]) {
                    // The sample after a rejected one is the safe point of the sample before it.
                    assert.equal(seen[i][0], seen[i - 2][0] + seen[i - 2][1]);
                    backSteps++;
                }
            }
            assert.ok(backSteps >= 1, 'no step was rejected');
            assert.ok(result.t <= 8 + 1e-12 && 8 - result.t <= DEFAULTS.epsilon * result.t, `t = ${result.t}`);
        });

        test(`${marcher.name}: camera inside is a hit at t = 0 after one evaluation`, () => {
            assert.deepEqual(marcher.march(unitSphere, [0.2, 0, 0], [1, 0, 0], DEFAULTS), { t: 0, steps: 1, status: 'hit' });
        });

        test(`${marcher.name}: a zero or non-finite direction is a miss at t = 0 with no evaluation`, () => {
            for (const rd of [[0, 0, 0], [Number.NaN, 0, 0], [Number.POSITIVE_INFINITY, 0, 0]] as Vec3[]) {
                assert.deepEqual(marcher.march(unitSphere, [-4, 0, 0], rd, DEFAULTS), { t: 0, steps: 0, status: 'miss' });
            }
        });

        test(`${marcher.name}: a direction too short for float32 (1e-20) is a miss at t = 0, as on the GPU`, () => {
            assert.deepEqual(marcher.march(unitSphere, [-4, 0, 0], [1e-20, 0, 0], DEFAULTS), { t: 0, steps: 0, status: 'miss' });
        });

        test(`${marcher.name}: a relaxed step that lands where the field is NaN steps back and finds the wall before it`, () => {
            // Floor and wall at x = 2.9, the field NaN beyond x = 3: long steps along the floor overshoot the wall into NaN.
            const broken = (p: Vec3) => (p[0] > 3 ? Number.NaN : Math.min(sdPlane(p, [0, 1, 0], 0), sdPlane(p, [-1, 0, 0], 2.9)));
            for (const ro of [[-4, 0.5, 0], [-4, 0.3, 0], [-4, 1, 0], [-3.7, 0.5, 0]] as Vec3[]) {
                const result = marcher.march(broken, ro, [1, 0, 0], DEFAULTS);
                const root = 2.9 - ro[0];
                assert.ok(result.status === 'hit' && result.t <= root + 1e-12 && root - result.t <= DEFAULTS.epsilon * root, `from ${ro}: ${JSON.stringify(result)}`);
            }
        });

        test(`${marcher.name}: a NaN field ends as a miss at a finite t`, () => {
            const result = marcher.march((p: Vec3) => (p[0] > -2 ? Number.NaN : -2 - p[0] + 0.5), [-4, 0, 0], [1, 0, 0], DEFAULTS);
            assert.equal(result.status, 'miss');
            assert.ok(Number.isFinite(result.t));
        });

        test(`${marcher.name}: an exhausted march is out-of-steps at a t known to be clear, never a hit`, () => {
            for (const maxSteps of [0, 1, 2, 5]) {
                const ro: Vec3 = [-4, 0.9999, 0];
                const result = marcher.march(unitSphere, ro, [1, 0, 0], { ...DEFAULTS, maxSteps });
                assert.equal(result.status, 'out-of-steps');
                assert.equal(result.steps, maxSteps);
                assert.ok(Number.isFinite(result.t) && result.t >= 0);
                assert.ok(result.t <= 4 - Math.sqrt(1 - 0.9999 ** 2) + 1e-12, `t = ${result.t} is past the sphere`);
            }
        });

        test(`${marcher.name}: a far limit short of the surface makes a miss`, () => {
            assert.equal(marcher.march(unitSphere, [-4, 0, 0], [1, 0, 0], { ...DEFAULTS, far: 2.5 }).status, 'miss');
        });

        test(`${marcher.name}: visit is called once per evaluation`, () => {
            let calls = 0;
            const result = marcher.march(unitSphere, [-4, 0.7, 0.2], [1, 0, 0], DEFAULTS, () => calls++);
            assert.equal(calls, result.steps);
        });
    }

    test('naive over-relaxation (no fall-back) tunnels through the thin torus where the fall-back does not', () => {
        // Stepping ω·f with no check is plain sphere tracing of a field that claims L = 1/ω.
        const torus = (p: Vec3) => sdTorus(p, TORUS.ring, TORUS.tube);
        const scene = REFERENCE_SCENES[2];
        let naiveMisses = 0;
        for (const { ro, rd } of cameraRays(scene, 96, 64).rays) {
            if (firstRoot(scene.polynomials(ro, rd), scene.far) === null) continue;
            if (raymarch(torus, ro, rd, { ...DEFAULTS, far: scene.far, lipschitz: 1 / 1.9 }).status === 'miss') naiveMisses++;
            assert.notEqual(raymarchOverRelaxed(torus, ro, rd, { ...DEFAULTS, far: scene.far, omega: 1.9 }).status, 'miss');
        }
        assert.ok(naiveMisses > 0, 'naive over-relaxation missed nothing');
    });
});
