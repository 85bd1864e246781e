// The renderer's pixel probe: one pixel's primary march and, from its hit, the march toward the sun,
// every evaluation kept for the slice to draw, with the closest approach that sets the penumbra.
// The marches are the twins of the GPU's (lib/march.ts, lib/light.ts) with the renderer's knobs.
import { ambientOcclusion, calcNormal } from '../light.ts';
import { type MarchResult, raymarch } from '../march.ts';
import { HERO, heroPixelRay, surfaceOffset } from '../scenes/hero.ts';
import { type Vec2, type Vec3, along, cross, normalize } from '../vec.ts';
import type { SlicePlane } from '../scenes/blob.ts';
import { type RenderKnobs, heroStageScene, shadowAt } from './shading.ts';
import { withNeeds } from './stages.ts';

export type Visit = { t: number; d: number };
export type ShadowProbe = {
    /** Where the shadow march starts: the hit lifted along its normal. */
    origin: Vec3;
    visits: Visit[];
    /** The sample whose closest miss (distance over t) is the smallest: it sets the penumbra. */
    closest: Visit & { ratio: number } | null;
    value: number;
};
export type Probe = {
    ro: Vec3;
    rd: Vec3;
    march: MarchResult;
    visits: Visit[];
    hit: { p: Vec3; n: Vec3; shadow: ShadowProbe | null; occlusion: number | null } | null;
};

export function probePixel(fragCoord: Vec2, resolution: Vec2, knobs: RenderKnobs): Probe {
    const scene = heroStageScene();
    const map = scene.map;
    const { ro, rd } = heroPixelRay(fragCoord, resolution);
    const visits: Visit[] = [];
    const march = raymarch(map, ro, rd, HERO.march, (t, d) => visits.push({ t, d }));
    if (march.status !== 'hit') return { ro, rd, march, visits, hit: null };
    const stages = withNeeds(knobs.stages);
    const p = along(ro, rd, march.t);
    const n = calcNormal(map, p, march.t);
    let shadow: ShadowProbe | null = null;
    if (stages.has('hardShadow')) {
        const shadowVisits: Visit[] = [];
        let closest: ShadowProbe['closest'] = null;
        const value = shadowAt(scene, p, n, march.t, knobs, (t, d, ratio) => {
            shadowVisits.push({ t, d });
            if (!closest || ratio < closest.ratio) closest = { t, d, ratio };
        });
        shadow = { origin: along(p, n, knobs.shadowOffset * surfaceOffset(march.t)), visits: shadowVisits, closest, value };
    }
    const occlusion = stages.has('occlusion') ? ambientOcclusion(map, p, n) : null;
    return { ro, rd, march, visits, hit: { p, n, shadow, occlusion } };
}

/**
 * The plane the slice shows: through the eye, holding the primary ray and the direction toward the
 * sun, so both marches lie in it. x runs along the ray, y is the sun's side of it.
 */
export function probePlane(probe: Probe): SlicePlane {
    const axisX = normalize(probe.rd);
    const normal = cross(axisX, HERO.sunDirection);
    const axisY = normalize(cross(normal, axisX));
    return { origin: probe.ro, axisX, axisY };
}
