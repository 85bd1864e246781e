// Float64 twins of the renderer's stages in shaders/render/: the shadow as the renderer asks it,
// the sky and fog, the display's tone map and gamma, and the colour of a pixel up to Lambert's
// stage (silhouette, normals as colour, plain grey lit by sun and sky), which tests check the GPU against.
import { type Rgb, smoothstep } from '../color.ts';
import { ambientOcclusion, calcNormal, hardShadow, lambert, softShadow, softShadowImproved, type Field3, type ShadowVisitor } from '../light.ts';
import { raymarch } from '../march.ts';
import { HERO, heroMap, heroPixelRay, surfaceOffset } from '../scenes/hero.ts';
import { type Vec2, type Vec3, along, dot } from '../vec.ts';
import { type Penumbra, type Stage, withNeeds } from './stages.ts';

/** The reader's knobs of the renderer, as its uniforms and switches carry them to the GPU. */
export type RenderKnobs = { stages: ReadonlySet<Stage>; penumbra: Penumbra; k: number; shadowSteps: number; shadowOffset: number };

export const LIGHTS = {
    sun: [1.0 * 2.6, 0.72 * 2.6, 0.45 * 2.6] as Rgb,
    sky: [0.30 * 0.55, 0.45 * 0.55, 0.80 * 0.55] as Rgb,
    bounce: [0.3, 0.2, 0.12] as Rgb,
    /** The surface colour before the materials stage. */
    grey: 0.5,
};

/** shadow() in heroShading.glsl: the march toward the sun from just above a hit, by the stages on. */
export function shadowAt(map: Field3, p: Vec3, n: Vec3, t: number, knobs: RenderKnobs, visit?: ShadowVisitor): number {
    const stages = withNeeds(knobs.stages);
    if (!stages.has('hardShadow')) return 1;
    const ro = along(p, n, knobs.shadowOffset * surfaceOffset(t));
    const { tmin, tmax } = HERO.shadow;
    if (!stages.has('softShadow')) return hardShadow(map, ro, HERO.sunDirection, tmin, tmax, knobs.shadowSteps, visit);
    const soft = knobs.penumbra === 'improved' ? softShadowImproved : softShadow;
    return soft(map, ro, HERO.sunDirection, tmin, tmax, knobs.k, knobs.shadowSteps, visit);
}

/** background() in skyFog.glsl: the dark sky with a warm glow toward the sun. */
export function background(rd: Vec3): Rgb {
    const horizon: Rgb = [0.020, 0.013, 0.016];
    const zenith: Rgb = [0.004, 0.005, 0.009];
    const up = smoothstep(-0.1, 0.25, rd[1]);
    const glow = Math.pow(Math.max(dot(rd, HERO.sunDirection), 0), 6) * 0.12;
    const warm: Rgb = [0.25, 0.13, 0.05];
    return horizon.map((h, i) => h + (zenith[i] - h) * up + warm[i] * glow) as Rgb;
}

/** fog() in skyFog.glsl: clear near the shapes, the far floor sinks into the sky. */
export function fog(color: Rgb, rd: Vec3, t: number): Rgb {
    const haze = Math.max(t - 3.5, 0);
    const clear = Math.exp(-0.07 * haze * haze);
    const sky = background(rd);
    return color.map((c, i) => sky[i] + (c - sky[i]) * clear) as Rgb;
}

/** displayColor() in gamma.glsl: the tone map's soft shoulder, then gamma 1/2.2. */
export function displayColor(linear: Rgb): Rgb {
    return linear.map((c) => Math.pow(1 - Math.exp(-1.2 * c), 1 / 2.2)) as Rgb;
}

/** light() in heroShading.glsl before the materials stage: grey, lit by the sun (shadowed), sky and bounce. */
export function greyLight(map: Field3, p: Vec3, n: Vec3, t: number, knobs: RenderKnobs): Rgb {
    const stages = withNeeds(knobs.stages);
    const diffuse = lambert(n, HERO.sunDirection);
    const sunlight = diffuse > 0 ? diffuse * shadowAt(map, p, n, t, knobs) : diffuse;
    const openness = stages.has('occlusion') ? ambientOcclusion(map, p, n) : 1;
    const skyLight = (0.55 + 0.45 * n[1]) * openness;
    const bounce = Math.min(Math.max(-n[1], 0), 1) * 0.25 * openness;
    return LIGHTS.sun.map((sun, i) => LIGHTS.grey * (sun * sunlight + LIGHTS.sky[i] * skyLight + LIGHTS.bounce[i] * bounce)) as Rgb;
}

/**
 * The renderer's colour at a pixel centre while materials, reflection and the cost view are off:
 * the silhouette, the normal as a colour, or grey light; with sky and fog and gamma as switched.
 */
export function plainStageColor(fragCoord: Vec2, resolution: Vec2, knobs: RenderKnobs): Rgb {
    const stages = withNeeds(knobs.stages);
    const map = heroMap(HERO.stillTime);
    const { ro, rd } = heroPixelRay(fragCoord, resolution);
    const march = raymarch(map, ro, rd, HERO.march);
    const sky = stages.has('skyFog');
    let color: Rgb;
    if (march.status !== 'hit') color = sky ? background(rd) : [0, 0, 0];
    else {
        const p = along(ro, rd, march.t);
        const n = stages.has('normals') ? calcNormal(map, p, march.t) : ([0, 0, 0] as Vec3);
        color = !stages.has('normals') ? [1, 1, 1] : !stages.has('lambert') ? (n.map((x) => 0.5 + 0.5 * x) as Rgb) : greyLight(map, p, n, march.t, knobs);
        if (sky) color = fog(color, rd, march.t);
    }
    return stages.has('gamma') ? displayColor(color) : color;
}
