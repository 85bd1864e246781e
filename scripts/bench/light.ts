// Error against run time, for light: Level 4's soft shadows, classic and improved penumbra, at
// several step counts, scored against an area light (many hard shadows averaged over a disc the
// size k stands for) and timed; and the renderer's evaluations per pixel and frame time by stage.
// measureLight drives tests/pages/light-bench.html; lightSection writes the report's markdown.
import type { Browser } from 'playwright-core';
import { openPage } from '../../tests/helpers/browser.ts';
import type { LightRequest } from '../../tests/pages/light-bench.ts';
import { calcNormal, hardShadow, lambert } from '../../lib/light.ts';
import { HERO, heroMap, heroPixelRay, surfaceOffset } from '../../lib/scenes/hero.ts';
import { STAGES, type Penumbra } from '../../lib/render/stages.ts';
import { STAGE_LABELS } from '../../widgets/parts/stage-switches.ts';
import { type Vec3, add, along, cross, normalize, scale } from '../../lib/vec.ts';

export const LIGHT_STEPS = [16, 24, 32, 48, 64];
const PENUMBRAS: Penumbra[] = ['classic', 'improved'];
const K = HERO.shadow.k;
const SCORE = { width: 160, height: 80 }; // the shadow's error is scored at these pixels
const FRAME = { width: 850, height: 426 }; // and timed, as the figure draws, at this size
const FRAMES = 3;
const DISC_SAMPLES = 48;
const REFERENCE_STEPS = 256;

type ShadowRow = { penumbra: Penumbra; steps: number; meanError: number; penumbraError: number; worstShare: number; exhausted: number; ms: number };
type StageRow = { stage: string; evaluations: number[]; ms: number };
export type LightResults = { shadows: ShadowRow[]; stages: StageRow[]; scored: number; inPenumbra: number };

/** Directions spread evenly (a sunflower spiral) over the disc of angular radius 1/k around the sun. */
function discDirections(): Vec3[] {
    const sun = HERO.sunDirection;
    const u = normalize(cross(sun, [0, 1, 0]));
    const v = cross(u, sun);
    return Array.from({ length: DISC_SAMPLES }, (_, i) => {
        const r = Math.sqrt((i + 0.5) / DISC_SAMPLES) / K;
        const a = i * 2.399963;
        return normalize(add(sun, add(scale(u, r * Math.cos(a)), scale(v, r * Math.sin(a)))));
    });
}

/** The reference: for each sun-facing hit, the share of the disc its hard shadows see; NaN elsewhere. */
function areaLightReference(): Float64Array {
    const map = heroMap(HERO.stillTime);
    const directions = discDirections();
    const { width, height } = SCORE;
    const reference = new Float64Array(width * height).fill(Number.NaN);
    const { tmin, tmax } = HERO.shadow;
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const { ro, rd } = heroPixelRay([x + 0.5, y + 0.5], [width, height]);
            const hit = raymarchHit(map, ro, rd);
            if (hit === null) continue;
            const p = along(ro, rd, hit);
            const n = calcNormal(map, p, hit);
            if (lambert(n, HERO.sunDirection) <= 0) continue;
            const start = along(p, n, surfaceOffset(hit));
            const seen = directions.reduce((sum, l) => sum + hardShadow(map, start, l, tmin, tmax, REFERENCE_STEPS), 0);
            reference[y * width + x] = seen / directions.length;
        }
    }
    return reference;
}

function raymarchHit(map: (p: Vec3) => number, ro: Vec3, rd: Vec3): number | null {
    let t = 0;
    for (let i = 0; i < HERO.march.maxSteps; i++) {
        const d = map(along(ro, rd, t));
        if (d <= HERO.march.epsilon * t) return t;
        t += d;
        if (t > HERO.march.far) return null;
    }
    return null;
}

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

export async function measureLight(browser: Browser, pagesUrl: string, log: (line: string) => void): Promise<LightResults> {
    const { page, problems } = await openPage(browser, pagesUrl + 'light-bench.html');
    await page.waitForFunction(() => typeof window.readLight === 'function');
    const request = (patch: Partial<LightRequest>): LightRequest => ({
        ...SCORE, stages: ['softShadow'], penumbra: 'classic', k: K, shadowSteps: 48, debug: [], ...patch,
    });
    log('light: the area-light reference');
    const reference = areaLightReference();
    const scored = reference.filter((r) => !Number.isNaN(r)).length;
    const inPenumbra = reference.filter((r) => r > 0.02 && r < 0.98).length;
    const shadows: ShadowRow[] = [];
    for (const penumbra of PENUMBRAS) {
        for (const steps of LIGHT_STEPS) {
            const raw = await page.evaluate((r) => window.readLight(r), request({ penumbra, shadowSteps: steps, debug: ['RAW_OUTPUT'] }));
            const counts = await page.evaluate((r) => window.readLight(r), request({ penumbra, shadowSteps: steps, debug: ['COST_OUTPUT'] }));
            let sum = 0, bad = 0, penumbraSum = 0, exhausted = 0;
            reference.forEach((r, i) => {
                if (Number.isNaN(r)) return;
                const error = Math.abs(raw[i * 4 + 3] - r);
                sum += error;
                if (error > 0.25) bad++;
                if (r > 0.02 && r < 0.98) penumbraSum += error;
                if (counts[i * 4 + 2] >= steps) exhausted++;
            });
            const times = await page.evaluate(({ r, frames }) => window.timeLight(r, frames), { r: request({ ...FRAME, penumbra, shadowSteps: steps, stages: ['softShadow', 'toneMap'] }), frames: FRAMES });
            shadows.push({ penumbra, steps, meanError: sum / scored, penumbraError: penumbraSum / inPenumbra, worstShare: bad / scored, exhausted: exhausted / scored, ms: median(times) });
            log(`light: ${penumbra} ${steps} steps`);
        }
    }
    const stages: StageRow[] = [];
    for (let i = 0; i <= STAGES.length; i++) {
        const on = STAGES.slice(0, i);
        const evaluations = await page.evaluate((r) => window.meanLight(r), request({ ...FRAME, stages: on, debug: ['COST_OUTPUT'] }));
        const times = await page.evaluate(({ r, frames }) => window.timeLight(r, frames), { r: request({ ...FRAME, stages: on }), frames: FRAMES });
        stages.push({ stage: i === 0 ? 'silhouette' : STAGE_LABELS[STAGES[i - 1]], evaluations, ms: median(times) });
        log(`light: stage ${i}`);
    }
    if (problems.console.length > 0) throw new Error(`the light page logged: ${problems.console.join('; ')}`);
    await page.close();
    return { shadows, stages, scored, inPenumbra };
}

export function lightSection(results: LightResults, renderer: string): string {
    const lines = [
        '## Error against run time, for light',
        '',
        `Level 4's renderer on ${renderer}, the hero's still moment. Soft shadows: the shadow value of every sun-facing hit at ${SCORE.width} × ${SCORE.height} (${results.scored} pixels) against an area light, ${DISC_SAMPLES} hard shadows of ${REFERENCE_STEPS} steps averaged over a disc of angular radius 1/k around the sun (k = ${K}), in float64; ms per frame of the renderer up to the soft shadow at ${FRAME.width} × ${FRAME.height} (median of ${FRAMES}).`,
        '',
        `Mean error over all of them, and over the ${results.inPenumbra} the area light leaves in penumbra (between 2 % and 98 % lit); the share off by more than 0.25; the share whose shadow march used every step.`,
        '',
        '| penumbra | shadow steps | mean error | in the penumbra | off by > 0.25 | out of steps | ms / frame |',
        '| --- | ---: | ---: | ---: | ---: | ---: | ---: |',
        ...results.shadows.map((r) => `| ${r.penumbra} | ${r.steps} | ${r.meanError.toFixed(4)} | ${r.penumbraError.toFixed(3)} | ${(100 * r.worstShare).toFixed(2)} % | ${(100 * r.exhausted).toFixed(2)} % | ${r.ms.toFixed(0)} |`),
        '',
        `The renderer's map() evaluations per pixel, as the GPU counted them, and ms per frame, with the stages switched on in order, at ${FRAME.width} × ${FRAME.height}:`,
        '',
        '| stages up to | marches | normals | shadow march | occlusion taps | total | ms / frame |',
        '| --- | ---: | ---: | ---: | ---: | ---: | ---: |',
        ...results.stages.map((r) => `| ${r.stage} | ${r.evaluations.map((e) => e.toFixed(1)).join(' | ')} | ${r.evaluations.reduce((a, b) => a + b, 0).toFixed(1)} | ${r.ms.toFixed(0)} |`),
        '',
    ];
    return lines.join('\n');
}
