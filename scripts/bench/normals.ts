// The normals benchmark: forward, central and tetrahedral estimates × h from 1e-1 to 1e-6 (the
// reference scenes are about one unit across) at the analytic hit points of the reference scenes,
// estimated on the GPU in float32 (tests/pages/normals.html) and by the float64 twin, each scored
// against a float64 high-precision gradient; writes bench/NORMALS.md and bench/normals.svg.
import type { Page } from 'playwright-core';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { glslInt } from '../../lib/glsl/compose.ts';
import { calcNormalCentral, calcNormalForward, calcNormalTetrahedral } from '../../lib/light.ts';
import { firstRoot } from '../../lib/roots.ts';
import { DEFAULT_SHAPE, shapeUniforms } from '../../lib/scenes/march-rays.ts';
import { REFERENCE_SCENES, cameraRays } from '../../lib/scenes/reference.ts';
import { type Vec3, along, dot } from '../../lib/vec.ts';
import type { NormalsResult } from '../../tests/pages/normals.ts';
import { launch } from '../../tests/helpers/browser.ts';
import { normalsPlot } from './normals-plot.ts';

const [WIDTH, HEIGHT, FRAMES] = [160, 120, 15];
export const H_VALUES = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6];
export const ESTIMATORS = [
    { name: 'forward', evaluations: 4, define: 'NORMAL_FORWARD', twin: calcNormalForward },
    { name: 'central', evaluations: 6, define: 'NORMAL_CENTRAL', twin: calcNormalCentral },
    { name: 'tetrahedral', evaluations: 4, define: '', twin: calcNormalTetrahedral },
];

export type NormalsRow = { estimator: string; evaluations: number; h: number; gpuP50: number; gpuP99: number; twinP50: number; twinP99: number; gpuMs: number; points: number };

type Prepared = { glslScene: number; map: (p: Vec3) => number; points: Vec3[]; exact: Vec3[] };

/**
 * Each hit on the scene's curved surface (its first polynomial: sphere, torus or ellipsoid; the ground
 * plane is left out, since every estimator is exact on a plane) rounded to float32 as the GPU sees it,
 * with the field's gradient there from float64 central differences at h = 1e-5.
 */
function prepare(): Prepared[] {
    return REFERENCE_SCENES.map((scene) => {
        const points: Vec3[] = [];
        for (const { ro, rd } of cameraRays(scene, WIDTH, HEIGHT).rays) {
            const polynomials = scene.polynomials(ro, rd);
            const t = firstRoot(polynomials, scene.far);
            if (t !== null && t === firstRoot(polynomials.slice(0, 1), scene.far)) points.push(along(ro, rd, t).map(Math.fround) as unknown as Vec3);
        }
        return { glslScene: scene.glslScene, map: scene.map, points, exact: points.map((p) => calcNormalCentral(scene.map, p, 1e-5)) };
    });
}

const degrees = (a: Vec3, b: Vec3) => (Math.acos(Math.min(1, Math.max(-1, dot(a, b)))) * 180) / Math.PI;
const quantile = (sorted: number[], q: number) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];

export async function measureNormals(page: Page): Promise<NormalsRow[]> {
    const scenes = prepare();
    const rows: NormalsRow[] = [];
    for (const estimator of ESTIMATORS) {
        for (const h of H_VALUES) {
            const gpuErrors: number[] = [], twinErrors: number[] = [];
            let gpuMs = 0;
            for (const scene of scenes) {
                const padded = [...scene.points, ...Array(WIDTH * HEIGHT - scene.points.length).fill([0, 0, 0])];
                const request = {
                    width: WIDTH, height: HEIGHT, frames: FRAMES, points: Buffer.from(new Float32Array(padded.flat()).buffer).toString('base64'),
                    defines: { SCENE: glslInt(scene.glslScene), ...(estimator.define ? { [estimator.define]: true } : {}) },
                    uniforms: { ...shapeUniforms(DEFAULT_SHAPE), u_h: h },
                };
                const result: NormalsResult = await page.evaluate((r) => window.estimateNormals(r), request);
                const bytes = Buffer.from(result.normals, 'base64');
                const normals = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
                gpuMs += result.gpuMs / scenes.length;
                scene.points.forEach((p, i) => {
                    gpuErrors.push(degrees([normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]], scene.exact[i]));
                    twinErrors.push(degrees(estimator.twin(scene.map, p, h), scene.exact[i]));
                });
            }
            gpuErrors.sort((a, b) => a - b);
            twinErrors.sort((a, b) => a - b);
            rows.push({
                estimator: estimator.name, evaluations: estimator.evaluations, h, points: gpuErrors.length, gpuMs,
                gpuP50: quantile(gpuErrors, 0.5), gpuP99: quantile(gpuErrors, 0.99), twinP50: quantile(twinErrors, 0.5), twinP99: quantile(twinErrors, 0.99),
            });
        }
    }
    return rows;
}

const angle = (x: number) => (x < 1e-6 ? '< 1e-6' : x < 0.01 ? x.toExponential(1) : x.toPrecision(3));

/** The markdown section: one row per estimator and h. */
export function normalsSection(rows: NormalsRow[], renderer: string): string {
    const lines = [
        '## Normals: error against cost',
        '',
        `Angular error of the estimated normal, in degrees, at the analytic hit points on the curved surfaces of the four reference scenes (${rows[0].points} points from ${WIDTH} × ${HEIGHT} rays each; the ground plane left out, as every estimator is exact on a plane),`,
        'against the field\'s gradient from float64 central differences at h = 1e-5. GPU: float32 on ' + renderer + '; twin: the same estimator in float64.',
        'GPU ms is the median time of one pass over all points of one scene (on a shared machine, so only roughly comparable); the cost to compare is the evaluations.',
        '',
        '| estimator | evaluations | h | GPU p50 | GPU p99 | twin p50 | twin p99 | GPU ms |',
        '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
        ...rows.map((r) => `| ${r.estimator} | ${r.evaluations} | ${r.h.toExponential(0)} | ${angle(r.gpuP50)} | ${angle(r.gpuP99)} | ${angle(r.twinP50)} | ${angle(r.twinP99)} | ${r.gpuMs.toFixed(2)} |`),
        '',
        '![p99 angular error against h](normals.svg)',
        '',
    ];
    return lines.join('\n');
}

/** Runs the benchmark against the served test pages and writes bench/NORMALS.md and bench/normals.svg. */
export async function runNormalsBench(root: string, pagesUrl: string): Promise<void> {
    const browser = await launch('llvmpipe');
    try {
        const page = await browser.newPage();
        await page.goto(`${pagesUrl}normals.html`);
        await page.waitForFunction(() => typeof window.estimateNormals === 'function');
        const renderer = await page.evaluate(() => {
            const gl = document.createElement('canvas').getContext('webgl2')!;
            const info = gl.getExtension('WEBGL_debug_renderer_info');
            return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
        });
        const rows = await measureNormals(page);
        writeFileSync(join(root, 'bench/NORMALS.md'), `# Normals benchmark\n\n${normalsSection(rows, renderer)}`);
        writeFileSync(join(root, 'bench/normals.svg'), normalsPlot(rows));
    } finally {
        await browser.close();
    }
}
