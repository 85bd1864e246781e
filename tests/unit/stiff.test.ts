// The stiff and extreme suite on the float64 twin (tests/browser/stiff.test.ts runs it on the GPU):
// grazing planes, far spheres, an L = 3 field with and without its Lipschitz factor, a field that
// is NaN beyond x = 0.3, every marcher.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { type MarchOptions, raymarch } from '../../lib/march.ts';
import { firstRoot, spherePolynomial } from '../../lib/roots.ts';
import { BROKEN_BEYOND_X, DEFAULT_SHAPE, MARCHERS, SCENES, STRETCHED_PLATE_LIPSCHITZ, marchWith, sceneMap } from '../../lib/scenes/march-rays.ts';
import { REFERENCE_SCENES, cameraRays } from '../../lib/scenes/reference.ts';
import { type Vec3, along, normalize } from '../../lib/vec.ts';

const ALL_MARCHERS = [
    { name: 'raymarch', marcher: MARCHERS.plain, omega: 1 },
    { name: 'over-relaxed ω = 1.6', marcher: MARCHERS.overRelaxed, omega: 1.6 },
    { name: 'auto-relaxed', marcher: MARCHERS.autoRelaxed, omega: 1 },
];

describe('stiff and extreme marches in the twin', () => {
    for (const degrees of [0.1, 1, 10, 90]) {
        test(`a plane grazed at ${degrees}°: a hit within the epsilon band, never past the root, in at most ln(1/ε)/sin θ steps`, () => {
            const angle = (degrees * Math.PI) / 180;
            const plane = sceneMap(SCENES.plane, { ...DEFAULT_SHAPE, normal: [0, 1, 0], height: 0 });
            const options: MarchOptions = { maxSteps: 1024, epsilon: 1e-3, far: 1e4 };
            for (const m of ALL_MARCHERS) {
                const result = marchWith(m.marcher, m.omega, plane, [0, 1, 0], [Math.cos(angle), -Math.sin(angle), 0], options);
                const root = 1 / Math.sin(angle);
                assert.equal(result.status, 'hit', m.name);
                assert.ok(result.t <= root * (1 + 1e-12) && (root - result.t) * Math.sin(angle) <= options.epsilon * result.t, `${m.name}: t ${result.t}, root ${root}`);
                // The gap to the plane shrinks by (1 − sin θ) per step: at most ln(1/ε) / sin θ steps to reach ε·t.
                assert.ok(result.steps <= 2 + Math.log(1 / options.epsilon) / Math.sin(angle), `${m.name}: ${result.steps} steps`);
            }
        });
    }

    for (const D of [1e4, 1e5]) {
        test(`a sphere at distance ${D}: every marcher hits the analytic root and misses beside it`, () => {
            const shape = { ...DEFAULT_SHAPE, centre: [0, 0, D] as Vec3, radius: D / 100 };
            const sphere = sceneMap(SCENES.sphere, shape);
            const options: MarchOptions = { maxSteps: 256, epsilon: 1e-4, far: 2 * D };
            for (const m of ALL_MARCHERS) {
                for (const fraction of [0, 0.5, 0.9, 1.05, 1.5]) {
                    const rd = normalize<Vec3>([fraction * shape.radius, 0, D]);
                    const root = firstRoot([spherePolynomial([0, 0, 0], rd, shape.centre, shape.radius)], options.far);
                    const result = marchWith(m.marcher, m.omega, sphere, [0, 0, 0], rd, options);
                    if (root === null) assert.equal(result.status, 'miss', m.name);
                    else assert.ok(result.status === 'hit' && Math.abs(result.t - root) <= 10 * options.epsilon * root, `${m.name}: ${JSON.stringify(result)}, root ${root}`);
                }
            }
        });
    }

    test(`a field with L = ${STRETCHED_PLATE_LIPSCHITZ} tunnels through a thin plate; its Lipschitz factor cures every marcher`, () => {
        const plate = sceneMap(SCENES.stretchedPlate, { ...DEFAULT_SHAPE, tube: 0.01 });
        const options: MarchOptions = { maxSteps: 256, epsilon: 1e-4, far: 20 };
        const straightDown: Vec3 = [0, -1, 0];
        const stretched = marchWith(MARCHERS.plain, 1, plate, [0, 1, 0], straightDown, options);
        assert.equal(stretched.status, 'miss', `the stretched field found the plate: ${JSON.stringify(stretched)}`);
        for (const m of ALL_MARCHERS) {
            const cured = marchWith(m.marcher, m.omega, plate, [0, 1, 0], straightDown, { ...options, lipschitz: STRETCHED_PLATE_LIPSCHITZ });
            assert.ok(cured.status === 'hit' && cured.t <= 0.99 && 0.99 - cured.t <= 1e-4, `${m.name}: ${JSON.stringify(cured)}`);
        }
    });

    test(`a field that is NaN beyond x = ${BROKEN_BEYOND_X}: no relaxed marcher misses a ray raymarch hits on a finite path`, () => {
        const scene = REFERENCE_SCENES[1];
        const broken = sceneMap(SCENES.brokenBeyond, DEFAULT_SHAPE);
        const options: MarchOptions = { maxSteps: 256, epsilon: 1e-3, far: scene.far };
        // The path to the root is a segment, so it stays finite when both of its ends lie at x ≤ 0.3.
        const finitePaths = cameraRays(scene, 192, 128).rays.filter(({ ro, rd }) => {
            const root = firstRoot(scene.polynomials(ro, rd), scene.far);
            return root !== null && ro[0] <= BROKEN_BEYOND_X && along(ro, rd, root)[0] <= BROKEN_BEYOND_X;
        });
        const found = finitePaths.filter(({ ro, rd }) => raymarch(broken, ro, rd, options).status === 'hit');
        assert.ok(found.length > 5000, `raymarch hit only ${found.length} of ${finitePaths.length} rays`);
        const relaxed: { name: string; marcher: number; omega: number }[] = [1.2, 1.6, 1.9].map((omega) => ({ name: `over-relaxed ω = ${omega}`, marcher: MARCHERS.overRelaxed, omega }));
        relaxed.push(ALL_MARCHERS[2]);
        for (const m of relaxed) {
            const falseMisses = found.filter(({ ro, rd }) => marchWith(m.marcher, m.omega, broken, ro, rd, options).status === 'miss');
            assert.equal(falseMisses.length, 0, `${m.name}: ${falseMisses.length} of ${found.length} rays missed`);
        }
    });
});
