// The stiff and extreme suite on the GPU, both back ends, against the float64 twin and analytic
// roots: tests/pages/march-rays.html marches each case's rays with every marcher of the library and
// reads (t, steps, status) back from a float target.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Browser, Page } from 'playwright-core';
import { BACKENDS, type Backend, type Site, launch, openPage } from '../helpers/browser.ts';
import { ROOT } from '../helpers/root.ts';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { bundleTestPages } from '../../scripts/test-pages.mjs';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { serve } from '../../scripts/static-server.mjs';
import { loadRays, marchRays } from '../helpers/march-rays.ts';
import { glslFloat, glslInt } from '../../lib/glsl/compose.ts';
import { MARCH_STATUS_BY_CODE, type MarchOptions, type MarchResult } from '../../lib/march.ts';
import { firstRoot } from '../../lib/roots.ts';
import { BROKEN_BEYOND_X, DEFAULT_SHAPE, MARCHERS, SCENES, STRETCHED_PLATE_LIPSCHITZ, type Shape, marchWith, sceneMap, shapeUniforms } from '../../lib/scenes/march-rays.ts';
import { REFERENCE_SCENES, cameraRays } from '../../lib/scenes/reference.ts';
import { type Vec3, along, normalize } from '../../lib/vec.ts';

const WIDTH = 64;
const ALL_MARCHERS = [
    { name: 'raymarch', marcher: MARCHERS.plain, omega: 1 },
    { name: 'over-relaxed ω = 1.6', marcher: MARCHERS.overRelaxed, omega: 1.6 },
    { name: 'auto-relaxed', marcher: MARCHERS.autoRelaxed, omega: 1 },
];

type Ray = { ro: Vec3; rd: Vec3 };
type Case = { scene: number; shape?: Partial<Shape>; options: MarchOptions; marcher: number; omega: number; rays: Ray[] };
type Outcome = { gpu: MarchResult; twin: MarchResult; ray: Ray };

const f32 = (v: Vec3): Vec3 => [Math.fround(v[0]), Math.fround(v[1]), Math.fround(v[2])];

/** Marches the case on the GPU and in the twin (on the float32-rounded rays the GPU sees). */
async function run(page: Page, c: Case): Promise<Outcome[]> {
    const height = Math.ceil(c.rays.length / WIDTH);
    const padded = [...c.rays, ...Array.from({ length: WIDTH * height - c.rays.length }, (): Ray => ({ ro: [0, 0, 0], rd: [0, 0, 0] }))];
    const shape = { ...DEFAULT_SHAPE, ...c.shape };
    await loadRays(page, WIDTH, height, padded.flatMap((r) => f32(r.ro)), padded.flatMap((r) => f32(r.rd)));
    const result = await marchRays(page, {
        MAX_STEPS: glslInt(c.options.maxSteps), SURFACE_EPSILON: glslFloat(c.options.epsilon), FAR_LIMIT: glslFloat(c.options.far),
        SCENE: String(c.scene), MARCHER: String(c.marcher), OMEGA: glslFloat(c.omega), MAP_LIPSCHITZ: glslFloat(c.options.lipschitz ?? 1),
    }, shapeUniforms(shape));
    const map = sceneMap(c.scene, shape);
    return c.rays.map((ray, i) => ({
        ray,
        gpu: { t: result.t[i], steps: result.steps[i], status: MARCH_STATUS_BY_CODE[result.status[i]] },
        twin: marchWith(c.marcher, c.omega, map, f32(ray.ro), f32(ray.rd), c.options),
    }));
}

function assertNoNaN(outcomes: Outcome[]) {
    for (const { gpu } of outcomes) {
        assert.ok(Number.isFinite(gpu.t) && Number.isFinite(gpu.steps), `a non-finite result: ${JSON.stringify(gpu)}`);
        assert.ok(gpu.status !== undefined, 'a status outside hit, miss, out-of-steps');
    }
}

/** Rays from the origin towards a sphere at distance D, inside (and outside) its disc. */
function farSphereRays(D: number, radius: number, fractions: number[]): Ray[] {
    const rays: Ray[] = [];
    for (const fraction of fractions) {
        for (let k = 0; k < 16; k++) {
            const angle = (2 * Math.PI * k) / 16;
            const offset = fraction * radius;
            rays.push({ ro: [0, 0, 0], rd: normalize<Vec3>([offset * Math.cos(angle), offset * Math.sin(angle), D]) });
        }
    }
    return rays;
}

/** Rays from the eye at `eye` towards points spread over the unit sphere's disc, fraction ≤ 0.9. */
function sphereRays(eye: Vec3): Ray[] {
    const rays: Ray[] = [];
    for (let i = 0; i < 8; i++) for (let j = 0; j < 8; j++) {
        const target: Vec3 = [(i / 7 - 0.5) * 1.2, (j / 7 - 0.5) * 1.2, 0];
        rays.push({ ro: eye, rd: normalize<Vec3>([target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]]) });
    }
    return rays;
}

const unitSphereRoot = (ray: Ray) => firstRoot([[ray.ro[0] ** 2 + ray.ro[1] ** 2 + ray.ro[2] ** 2 - 1, 2 * (ray.ro[0] * ray.rd[0] + ray.ro[1] * ray.rd[1] + ray.ro[2] * ray.rd[2]), 1]], 1e9);

for (const backend of Object.keys(BACKENDS) as Backend[]) {
    describe(`stiff and extreme marches on ${backend}`, () => {
        let browser: Browser;
        let site: Site;
        let page: Page;
        before(async () => {
            const dir = await bundleTestPages(ROOT);
            [browser, site] = await Promise.all([launch(backend), serve(dir)]);
            ({ page } = await openPage(browser, site.url + 'march-rays.html'));
            await page.waitForFunction(() => typeof window.marchRays === 'function');
        });
        after(async () => {
            await browser?.close();
            await site?.close();
        });

        test(`the renderer is ${backend}`, async () => {
            assert.match(await page.evaluate(() => window.renderer()), BACKENDS[backend].renderer);
        });

        for (const degrees of [0.1, 1, 10, 90]) {
            test(`a plane grazed at ${degrees}°: every marcher hits within the epsilon band, never past the root`, async () => {
                const angle = (degrees * Math.PI) / 180;
                const rays: Ray[] = Array.from({ length: 16 }, (_, k) => {
                    const azimuth = (2 * Math.PI * k) / 16;
                    return { ro: [0, 0.5 + 0.1 * k, 0], rd: [Math.cos(angle) * Math.cos(azimuth), -Math.sin(angle), Math.cos(angle) * Math.sin(azimuth)] };
                });
                const options = { maxSteps: 1024, epsilon: 1e-3, far: 1e4 };
                for (const m of ALL_MARCHERS) {
                    const outcomes = await run(page, { scene: SCENES.plane, shape: { normal: [0, 1, 0], height: 0 }, options, ...m, rays });
                    assertNoNaN(outcomes);
                    for (const { gpu, twin, ray } of outcomes) {
                        const root = ray.ro[1] / Math.sin(angle);
                        assert.equal(gpu.status, 'hit', `${m.name}: ${JSON.stringify(gpu)} for root ${root}`);
                        assert.ok(gpu.t <= root * (1 + 1e-5), `${m.name}: t ${gpu.t} past the root ${root}`);
                        assert.ok((root - gpu.t) * Math.sin(angle) <= options.epsilon * gpu.t * (1 + 1e-3) + 1e-5 * root, `${m.name}: t ${gpu.t} short of ${root}`);
                        // The auto-relaxed slope is a difference quotient: float32 noise in it moves the count a little.
                        assert.ok(Math.abs(gpu.steps - twin.steps) <= Math.max(2, 0.1 * twin.steps), `${m.name}: ${gpu.steps} steps on the GPU, ${twin.steps} in the twin`);
                    }
                }
            });
        }

        for (const D of [1e4, 1e5]) {
            test(`a sphere at distance ${D} in float32: no false miss, no false hit, depth within the band`, async () => {
                const radius = D / 100;
                const inner = farSphereRays(D, radius, [0, 0.3, 0.6, 0.9]);
                const outer = farSphereRays(D, radius, [1.05, 1.5]);
                const options = { maxSteps: 256, epsilon: 1e-4, far: 2 * D };
                for (const m of ALL_MARCHERS) {
                    const outcomes = await run(page, { scene: SCENES.sphere, shape: { centre: [0, 0, D], radius }, options, ...m, rays: [...inner, ...outer] });
                    assertNoNaN(outcomes);
                    outcomes.forEach(({ gpu, ray }, i) => {
                        if (i >= inner.length) return assert.equal(gpu.status, 'miss', `${m.name}: a ray clear of the sphere: ${JSON.stringify(gpu)}`);
                        const root = firstRoot([[D * D - radius * radius, -2 * D * ray.rd[2], 1]], options.far)!;
                        assert.equal(gpu.status, 'hit', `${m.name}: ${JSON.stringify(gpu)} for root ${root}`);
                        assert.ok(Math.abs(gpu.t - root) <= 10 * options.epsilon * root, `${m.name}: t ${gpu.t} against root ${root}`);
                    });
                }
            });
        }

        test('a camera inside the surface: a hit at t = 0 after one evaluation, for every marcher', async () => {
            const rays: Ray[] = Array.from({ length: 64 }, (_, k) => ({ ro: [0.2, 0.1, 0], rd: normalize<Vec3>([Math.cos(k), Math.sin(1.7 * k), Math.cos(2.3 * k)]) }));
            for (const m of ALL_MARCHERS) {
                for (const { gpu } of await run(page, { scene: SCENES.sphere, options: { maxSteps: 64, epsilon: 1e-3, far: 20 }, ...m, rays })) {
                    assert.deepEqual(gpu, { t: 0, steps: 1, status: 'hit' }, m.name);
                }
            }
        });

        test('epsilon 0 still converges: the threshold stays at float32 resolution of t', async () => {
            const rays = sphereRays([0, 0, -4]);
            for (const m of ALL_MARCHERS) {
                for (const { gpu, ray } of await run(page, { scene: SCENES.sphere, options: { maxSteps: 128, epsilon: 0, far: 20 }, ...m, rays })) {
                    const root = unitSphereRoot(ray)!;
                    assert.equal(gpu.status, 'hit', `${m.name}: ${JSON.stringify(gpu)}`);
                    assert.ok(gpu.steps < 64, `${m.name}: ${gpu.steps} steps`);
                    assert.ok(Math.abs(gpu.t - root) < 1e-5, `${m.name}: t ${gpu.t} against ${root}`);
                }
            }
        });

        for (const maxSteps of [0, 1]) {
            test(`MAX_STEPS = ${maxSteps}: every ray is out-of-steps with ${maxSteps} evaluations, as the twin says`, async () => {
                for (const m of ALL_MARCHERS) {
                    for (const { gpu, twin } of await run(page, { scene: SCENES.sphere, options: { maxSteps, epsilon: 1e-3, far: 20 }, ...m, rays: sphereRays([0, 0, -4]) })) {
                        assert.equal(gpu.status, 'out-of-steps', m.name);
                        assert.equal(gpu.steps, maxSteps, m.name);
                        assert.ok(Math.abs(gpu.t - twin.t) < 1e-5, `${m.name}: t ${gpu.t}, twin ${twin.t}`);
                    }
                }
            });
        }

        test('a far limit short of the surface: every ray is a miss', async () => {
            for (const m of ALL_MARCHERS) {
                for (const { gpu } of await run(page, { scene: SCENES.sphere, options: { maxSteps: 64, epsilon: 1e-3, far: 2.5 }, ...m, rays: sphereRays([0, 0, -4]) })) {
                    assert.equal(gpu.status, 'miss', m.name);
                }
            }
        });

        test('a zero, non-finite or vanishing direction and a NaN field give a miss, never a NaN, as in the twin', async () => {
            const rays: Ray[] = [
                { ro: [0, 0, -4], rd: [0, 0, 0] },
                { ro: [0, 0, -4], rd: [1e-20, 0, 0] }, // its square is a float32 subnormal, flushed to 0
                { ro: [0, 0, -4], rd: [Number.POSITIVE_INFINITY, 0, 0] },
                { ro: [0, 0, -4], rd: [Number.NaN, 0, 1] },
                { ro: [Number.NaN, 0, -4], rd: [0, 0, 1] }, // the field is NaN from the first evaluation
            ];
            for (const m of ALL_MARCHERS) {
                const outcomes = await run(page, { scene: SCENES.sphere, options: { maxSteps: 64, epsilon: 1e-3, far: 20 }, ...m, rays });
                assertNoNaN(outcomes);
                assert.deepEqual(outcomes.map((o) => o.gpu), [
                    { t: 0, steps: 0, status: 'miss' }, { t: 0, steps: 0, status: 'miss' }, { t: 0, steps: 0, status: 'miss' }, { t: 0, steps: 0, status: 'miss' }, { t: 0, steps: 1, status: 'miss' },
                ], m.name);
                assert.deepEqual(outcomes.map((o) => o.twin), outcomes.map((o) => o.gpu), `${m.name}: the twin disagrees`);
            }
        });

        test(`a field with L = ${STRETCHED_PLATE_LIPSCHITZ} tunnels through a thin plate, and MAP_LIPSCHITZ = ${STRETCHED_PLATE_LIPSCHITZ} cures it`, async () => {
            const rays: Ray[] = Array.from({ length: 64 }, (_, k) => {
                const elevation = ((20 + k) * Math.PI) / 180;
                return { ro: [0, 1, 0], rd: [Math.cos(elevation) * Math.cos(k), -Math.sin(elevation), Math.cos(elevation) * Math.sin(k)] };
            });
            const rootOf = (ray: Ray) => (1 - 0.01) / -ray.rd[1];
            const options = { maxSteps: 256, epsilon: 1e-4, far: 20 };
            const shape = { tube: 0.01 };
            const stretched = await run(page, { scene: SCENES.stretchedPlate, shape, options, marcher: MARCHERS.plain, omega: 1, rays });
            const tunnelled = stretched.filter(({ gpu, ray }) => gpu.status === 'miss' || gpu.t > rootOf(ray) + 0.02 / -ray.rd[1]);
            assert.ok(tunnelled.length > rays.length / 4, `only ${tunnelled.length} of ${rays.length} rays tunnelled`);
            for (const m of ALL_MARCHERS) {
                for (const { gpu, ray } of await run(page, { scene: SCENES.stretchedPlate, shape, options: { ...options, lipschitz: STRETCHED_PLATE_LIPSCHITZ }, ...m, rays })) {
                    assert.equal(gpu.status, 'hit', m.name);
                    assert.ok(gpu.t <= rootOf(ray) * (1 + 1e-5) && rootOf(ray) - gpu.t < 1e-3, `${m.name}: t ${gpu.t} against root ${rootOf(ray)}`);
                }
            }
        });

        test(`a field NaN beyond x = ${BROKEN_BEYOND_X}: no relaxed marcher misses a ray raymarch hits on a finite path`, async () => {
            const scene = REFERENCE_SCENES[1];
            // The path to the root is a segment: finite when both of its ends lie at x ≤ 0.3.
            const rays = cameraRays(scene, 128, 96).rays.map(({ ro, rd }) => ({ ro: f32(ro), rd: f32(rd) })).filter((ray) => {
                const root = firstRoot(scene.polynomials(ray.ro, ray.rd), scene.far);
                return root !== null && ray.ro[0] <= BROKEN_BEYOND_X && along(ray.ro, ray.rd, root)[0] <= BROKEN_BEYOND_X;
            });
            const options = { maxSteps: 256, epsilon: 1e-3, far: scene.far };
            const plain = await run(page, { scene: SCENES.brokenBeyond, options, marcher: MARCHERS.plain, omega: 1, rays });
            const found = plain.map(({ gpu }) => gpu.status === 'hit');
            assert.ok(found.filter(Boolean).length > 0.9 * rays.length, `raymarch hit only ${found.filter(Boolean).length} of ${rays.length}`);
            for (const m of [...ALL_MARCHERS.slice(1), { name: 'over-relaxed ω = 1.9', marcher: MARCHERS.overRelaxed, omega: 1.9 }]) {
                const outcomes = await run(page, { scene: SCENES.brokenBeyond, options, ...m, rays });
                assertNoNaN(outcomes);
                const falseMisses = outcomes.filter(({ gpu }, i) => found[i] && gpu.status === 'miss').length;
                const twinMisses = outcomes.filter(({ twin }, i) => plain[i].twin.status === 'hit' && twin.status === 'miss').length;
                assert.equal(falseMisses, 0, `${m.name}: ${falseMisses} of ${rays.length} rays missed on the GPU`);
                assert.equal(twinMisses, 0, `${m.name}: ${twinMisses} of ${rays.length} rays missed in the twin`);
            }
        });

        test('the thin torus (R = 1, r = 0.02): no false miss for any marcher; naive over-relaxation without the fall-back misses', async () => {
            const scene = REFERENCE_SCENES[2];
            const rays = cameraRays(scene, 96, 64).rays.map(({ ro, rd }) => ({ ro, rd }));
            const roots = rays.map((ray) => firstRoot(scene.polynomials(f32(ray.ro), f32(ray.rd)), scene.far));
            const options = { maxSteps: 256, epsilon: 1e-3, far: scene.far };
            const falseMisses = (outcomes: Outcome[]) => outcomes.filter(({ gpu }, i) => roots[i] !== null && gpu.status === 'miss').length;
            for (const m of [...ALL_MARCHERS, { name: 'over-relaxed ω = 1.9', marcher: MARCHERS.overRelaxed, omega: 1.9 }]) {
                assert.equal(falseMisses(await run(page, { scene: SCENES.torus, options, ...m, rays })), 0, m.name);
            }
            // Stepping 1.9·f unchecked is sphere tracing of a field that claims L = 1/1.9.
            const naive = await run(page, { scene: SCENES.torus, options: { ...options, lipschitz: 1 / 1.9 }, marcher: MARCHERS.plain, omega: 1, rays });
            assert.ok(falseMisses(naive) > 0, 'naive over-relaxation missed nothing');
        });
    });
}
