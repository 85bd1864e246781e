// The benchmark's float32 extremes on the GPU: spheres at distance 1e4 and 1e5 (false misses
// against analytic roots) and a camera inside a surface (evaluations until it resolves).
import type { Page } from 'playwright-core';
import { glslFloat } from '../../lib/glsl/compose.ts';
import { pinholeRay } from '../../lib/camera.ts';
import { firstRoot, spherePolynomial } from '../../lib/roots.ts';
import { DEFAULT_SHAPE, SCENES, shapeUniforms } from '../../lib/scenes/march-rays.ts';
import { type Vec3, normalize } from '../../lib/vec.ts';
import { loadRays, marchRays } from '../../tests/helpers/march-rays.ts';
import { MARCHER_SPECS } from './march-rows.ts';

const SIZE = 64;

export type FarRow = { distance: number; marcher: string; raysWithRoot: number; falseMisses: number; hits: number };
export type InsideRow = { marcher: string; maxEvaluations: number; allHitAtZero: boolean };

function grid(eye: Vec3, forward: Vec3, spread: number): { ro: Vec3; rd: Vec3 }[] {
    const rays: { ro: Vec3; rd: Vec3 }[] = [];
    for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
        const uv: [number, number] = [((2 * (x + 0.5)) / SIZE - 1) * spread, ((2 * (y + 0.5)) / SIZE - 1) * spread];
        const rd = pinholeRay(forward, uv, 1);
        rays.push({ ro: eye.map(Math.fround) as unknown as Vec3, rd: rd.map(Math.fround) as unknown as Vec3 });
    }
    return rays;
}

const defines = (maxSteps: number, epsilon: number, far: number, spec: typeof MARCHER_SPECS[number]) => ({
    MAX_STEPS: String(maxSteps), SURFACE_EPSILON: glslFloat(epsilon), FAR_LIMIT: glslFloat(far),
    SCENE: String(SCENES.sphere), MARCHER: String(spec.marcher), OMEGA: glslFloat(spec.omega),
});

export async function measureFarSpheres(page: Page): Promise<FarRow[]> {
    const rows: FarRow[] = [];
    for (const distance of [1e4, 1e5]) {
        const shape = { ...DEFAULT_SHAPE, centre: [0, 0, distance] as Vec3, radius: distance / 100 };
        const rays = grid([0, 0, 0], [0, 0, 1], 0.015); // the disc spans tan 0.01: rays inside, around and beside it
        const roots = rays.map(({ ro, rd }) => firstRoot([spherePolynomial(ro, rd, shape.centre, shape.radius)], 2 * distance));
        await loadRays(page, SIZE, SIZE, rays.flatMap((r) => [...r.ro]), rays.flatMap((r) => [...r.rd]));
        for (const spec of MARCHER_SPECS) {
            const result = await marchRays(page, defines(256, 1e-4, 2 * distance, spec), shapeUniforms(shape));
            rows.push({
                distance, marcher: spec.name, raysWithRoot: roots.filter((r) => r !== null).length,
                falseMisses: roots.filter((r, i) => r !== null && result.status[i] === 2).length,
                hits: result.status.filter((s) => s === 1).length,
            });
        }
    }
    return rows;
}

export async function measureCameraInside(page: Page): Promise<InsideRow[]> {
    const rays = grid([0.2, 0.1, 0], normalize<Vec3>([1, 0.3, 0.2]), 1);
    await loadRays(page, SIZE, SIZE, rays.flatMap((r) => [...r.ro]), rays.flatMap((r) => [...r.rd]));
    const rows: InsideRow[] = [];
    for (const spec of MARCHER_SPECS) {
        const result = await marchRays(page, defines(128, 1e-3, 20, spec), shapeUniforms(DEFAULT_SHAPE));
        rows.push({
            marcher: spec.name, maxEvaluations: Math.max(...result.steps),
            allHitAtZero: result.status.every((s, i) => s === 1 && result.t[i] === 0),
        });
    }
    return rows;
}
