// The benchmark's march rows: every reference scene × epsilon × MAX_STEPS × marcher marched on the
// GPU by tests/pages/march-rays.html, scored against analytic roots in float64.
import type { Page } from 'playwright-core';
import { glslFloat, glslInt } from '../../lib/glsl/compose.ts';
import type { MarchStatus } from '../../lib/march.ts';
import { firstRoot } from '../../lib/roots.ts';
import { DEFAULT_SHAPE, MARCHERS, shapeUniforms } from '../../lib/scenes/march-rays.ts';
import { REFERENCE_SCENES, type ReferenceScene, cameraRays } from '../../lib/scenes/reference.ts';
import { FLOAT32_RESOLUTION } from '../../lib/march.ts';
import { type Vec3, along } from '../../lib/vec.ts';
import { loadRays, marchRays } from '../../tests/helpers/march-rays.ts';

export const WIDTH = 256;
export const HEIGHT = 192;
export const FRAMES = 30;
export const MAX_STEPS = [16, 32, 64, 128, 256, 512];
export const MARCHER_SPECS = [
    { name: 'sphere tracing (ω = 1)', marcher: MARCHERS.plain, omega: 1 },
    { name: 'over-relaxed ω = 1.2', marcher: MARCHERS.overRelaxed, omega: 1.2 },
    { name: 'over-relaxed ω = 1.6', marcher: MARCHERS.overRelaxed, omega: 1.6 },
    { name: 'auto-relaxed', marcher: MARCHERS.autoRelaxed, omega: 1 },
];

/** The five epsilons; "half a pixel" is half a pixel's angular footprint at the benchmark size. */
export function epsilons(scene: ReferenceScene): { label: string; value: number }[] {
    const halfPixel = 0.5 * (2 / Math.min(WIDTH, HEIGHT) / scene.focal);
    return [
        { label: '1e-2', value: 1e-2 }, { label: `half pixel (${halfPixel.toExponential(2)})`, value: halfPixel },
        { label: '1e-3', value: 1e-3 }, { label: '1e-4', value: 1e-4 }, { label: '1e-5', value: 1e-5 },
    ];
}

export type Row = {
    scene: string; epsilonLabel: string; epsilon: number; maxSteps: number; marcher: string;
    meanEvaluations: number; p95Evaluations: number;
    falseMisses: number; falseHits: number; rays: number; raysWithRoot: number;
    depthMean: number; depthP99: number; depthMax: number;
    exhaustedShare: number; gpuMs: number;
};

type PreparedScene = { scene: ReferenceScene; origins: number[]; directions: number[]; roots: (number | null)[]; rays: { ro: Vec3; rd: Vec3 }[]; pixelAngle: number };

const STATUS: Record<number, MarchStatus> = { 1: 'hit', 2: 'miss', 3: 'out-of-steps' };

export function prepare(scene: ReferenceScene): PreparedScene {
    const { rays, pixelAngle } = cameraRays(scene, WIDTH, HEIGHT);
    const rounded = rays.map(({ ro, rd }) => ({ ro: ro.map(Math.fround) as unknown as Vec3, rd: rd.map(Math.fround) as unknown as Vec3 }));
    return {
        scene, rays: rounded, pixelAngle,
        origins: rounded.flatMap((r) => [...r.ro]), directions: rounded.flatMap((r) => [...r.rd]),
        roots: rounded.map(({ ro, rd }) => firstRoot(scene.polynomials(ro, rd), scene.far)),
    };
}

function quantile(sorted: number[], q: number): number {
    if (sorted.length === 0) return 0;
    return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
}

export async function measureRow(page: Page, prepared: PreparedScene, epsilon: { label: string; value: number }, maxSteps: number, spec: typeof MARCHER_SPECS[number]): Promise<Row> {
    const { scene, roots, rays, pixelAngle } = prepared;
    const result = await marchRays(page, {
        MAX_STEPS: glslInt(maxSteps), SURFACE_EPSILON: glslFloat(epsilon.value), FAR_LIMIT: glslFloat(scene.far),
        SCENE: String(scene.glslScene), MARCHER: String(spec.marcher), OMEGA: glslFloat(spec.omega),
    }, shapeUniforms(DEFAULT_SHAPE), FRAMES);
    const steps: number[] = [];
    const depth: number[] = [];
    let falseMisses = 0;
    let falseHits = 0;
    let exhausted = 0;
    const band = Math.max(epsilon.value, FLOAT32_RESOLUTION);
    for (let i = 0; i < rays.length; i++) {
        const t = result.t[i];
        const status = STATUS[result.status[i]];
        steps.push(result.steps[i]);
        const root = roots[i];
        if (status === 'out-of-steps') exhausted++;
        if (root !== null && status === 'miss') falseMisses++;
        if (status === 'hit' && root === null && scene.map(along(rays[i].ro, rays[i].rd, t)) > 2 * band * t + 1e-5) falseHits++;
        if (status === 'hit' && root !== null) depth.push(Math.abs(t - root) / (pixelAngle * Math.max(root, 1e-6)));
    }
    steps.sort((a, b) => a - b);
    depth.sort((a, b) => a - b);
    const frames = [...result.frameMs].sort((a, b) => a - b);
    return {
        scene: scene.name, epsilonLabel: epsilon.label, epsilon: epsilon.value, maxSteps, marcher: spec.name,
        meanEvaluations: steps.reduce((a, b) => a + b, 0) / steps.length, p95Evaluations: quantile(steps, 0.95),
        falseMisses, falseHits, rays: rays.length, raysWithRoot: roots.filter((r) => r !== null).length,
        depthMean: depth.length ? depth.reduce((a, b) => a + b, 0) / depth.length : 0, depthP99: quantile(depth, 0.99), depthMax: depth.at(-1) ?? 0,
        exhaustedShare: exhausted / rays.length, gpuMs: quantile(frames, 0.5),
    };
}

export async function measureAllRows(page: Page, log: (line: string) => void): Promise<Row[]> {
    const rows: Row[] = [];
    for (const scene of REFERENCE_SCENES) {
        const prepared = prepare(scene);
        await loadRays(page, WIDTH, HEIGHT, prepared.origins, prepared.directions);
        for (const epsilon of epsilons(scene)) {
            for (const maxSteps of MAX_STEPS) {
                for (const spec of MARCHER_SPECS) rows.push(await measureRow(page, prepared, epsilon, maxSteps, spec));
            }
            log(`  ${scene.name}, ε = ${epsilon.label}: ${rows.length} rows`);
        }
    }
    return rows;
}
