// The benchmark's hit-depth rows, in the float64 twin against analytic roots: where a hit puts the
// surface, as the last sample t, as t + f/L (what every marcher reports, no evaluation, never past
// the root; the proof is beside marchSurfaceDepth in shaders/march/march.glsl), and as the secant
// root of the last two samples (no evaluation either, but nothing keeps it before the surface).
import { raymarch } from '../../lib/march.ts';
import { firstRoot, planePolynomial } from '../../lib/roots.ts';
import { REFERENCE_SCENES, cameraRays } from '../../lib/scenes/reference.ts';
import { sdPlane } from '../../lib/sdf.ts';
import type { Vec3 } from '../../lib/vec.ts';
import { HEIGHT, WIDTH } from './march-rows.ts';
import { fixed, table } from './markdown.ts';

export type HitDepthRow = {
    scene: string; epsilonLabel: string; hits: number;
    /** p99 depth error in pixel footprints and the count of hits past the root, per placement. */
    last: { p99: number; past: number }; sphereStep: { p99: number; past: number }; secant: { p99: number; past: number };
};

type Case = { scene: string; map: (p: Vec3) => number; far: number; rays: { ro: Vec3; rd: Vec3; root: number | null }[] };

const p99 = (values: number[]) => [...values].sort((a, b) => a - b)[Math.min(values.length - 1, Math.floor(0.99 * values.length))] ?? 0;

/** A camera 1 above the ground looking 0.1° to 5° below the horizon, 64 rays per degree band. */
function grazingPlane(): Case {
    const rays: Case['rays'] = [];
    for (let i = 0; i < 320; i++) {
        const angle = ((0.1 + (4.9 * i) / 319) * Math.PI) / 180;
        const ro: Vec3 = [0, 1, 0];
        const rd: Vec3 = [Math.cos(angle), -Math.sin(angle), 0];
        rays.push({ ro, rd, root: firstRoot([planePolynomial(ro, rd, [0, 1, 0], 0)], 1e4) });
    }
    return { scene: 'grazing plane, 0.1° to 5° below the horizon', map: (p) => sdPlane(p, [0, 1, 0], 0), far: 1e4, rays };
}

function score(c: Case, epsilon: number, pixelAngle: number) {
    const errors = { last: [] as number[], sphereStep: [] as number[], secant: [] as number[] };
    const past = { last: 0, sphereStep: 0, secant: 0 };
    for (const { ro, rd, root } of c.rays) {
        const seen: [number, number][] = [];
        const result = raymarch(c.map, ro, rd, { maxSteps: 512, epsilon, far: c.far }, (t, d) => seen.push([t, d]));
        if (result.status !== 'hit' || root === null) continue;
        const [t, d] = seen.at(-1)!;
        const previous = seen.at(-2);
        const secantStep = previous && previous[1] > d ? (d * (t - previous[0])) / (previous[1] - d) : d;
        const placed = { last: t, sphereStep: result.t, secant: t + Math.max(secantStep, 0) };
        for (const key of ['last', 'sphereStep', 'secant'] as const) {
            errors[key].push(Math.abs(placed[key] - root) / (pixelAngle * Math.max(root, 1e-6)));
            if (placed[key] > root * (1 + 1e-12)) past[key]++;
        }
    }
    return { hits: errors.last.length, last: { p99: p99(errors.last), past: past.last }, sphereStep: { p99: p99(errors.sphereStep), past: past.sphereStep }, secant: { p99: p99(errors.secant), past: past.secant } };
}

export function measureHitDepth(): HitDepthRow[] {
    const rows: HitDepthRow[] = [];
    const { pixelAngle: referenceAngle } = cameraRays(REFERENCE_SCENES[0], WIDTH, HEIGHT);
    const cases = REFERENCE_SCENES.map((scene) => {
        const { rays, pixelAngle } = cameraRays(scene, WIDTH, HEIGHT);
        return { pixelAngle, c: { scene: scene.name, map: scene.map, far: scene.far, rays: rays.map(({ ro, rd }) => ({ ro, rd, root: firstRoot(scene.polynomials(ro, rd), scene.far) })) } };
    }).concat([{ pixelAngle: referenceAngle, c: grazingPlane() }]);
    for (const { c, pixelAngle } of cases) {
        for (const [label, epsilon] of [['half pixel', 0.5 * pixelAngle], ['1e-3', 1e-3]] as const) rows.push({ scene: c.scene, epsilonLabel: label, ...score(c, epsilon, pixelAngle) });
    }
    return rows;
}

/** The report's section on where a hit puts the surface. */
export function hitDepthSection(rows: HitDepthRow[]): string {
    const cell = (x: { p99: number; past: number }) => `${fixed(x.p99)} (${x.past} past)`;
    return `Where a hit puts the surface, in the float64 twin against analytic roots (256 × 192 rays per reference scene, 320 on the
grazing plane; MAX_STEPS = 512): p99 depth error in pixel footprints, and in brackets the hits placed past the root.
None of the three placements costs an evaluation. Every marcher reports **t + f/L**, one sphere step past its last sample:
the field's Lipschitz bound proves it never passes the first root (\`marchSurfaceDepth\` in \`shaders/march/march.glsl\`),
but it gains little on a grazing ray, where f is ε·t and the gap ε·t / sin θ. The **secant** root of the last two samples is
exact on a plane, but a field that curves away from the ray (the thin torus, a silhouette over the ground) carries it past
the surface, and no two samples can prove otherwise, so the library does not use it.

${table(['scene', 'ε', 'hits', 'last sample t', 't + f/L (reported)', 'secant'], rows.map((r) => [r.scene, r.epsilonLabel, r.hits, cell(r.last), cell(r.sphereStep), cell(r.secant)]))}`;
}
