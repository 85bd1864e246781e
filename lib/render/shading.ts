// Float64 twins of the renderer's stages (shaders/render/heroShading.glsl and its stage files) for a
// scene given as a field: the shadow as the renderer asks it, the sky and fog, the tone map and the
// display's gamma, the light a surface gets and the colour of a pixel by the stages on. The hero's own
// surfaces (its colours and mirrors) have no twin: its goldens cover them.
import { type Rgb, smoothstep } from '../color.ts';
import { ambientOcclusion, calcNormal, hardShadow, lambert, softShadow, softShadowImproved, type Field3, type ShadowVisitor } from '../light.ts';
import { type MarchOptions, raymarch } from '../march.ts';
import { HERO, heroMap, heroPixelRay, surfaceOffset } from '../scenes/hero.ts';
import { type Vec2, type Vec3, along, dot, scale, sub } from '../vec.ts';
import { type Penumbra, type Stage, withNeeds } from './stages.ts';

/** The reader's knobs of the renderer, as its uniforms and switches carry them to the GPU. */
export type RenderKnobs = { stages: ReadonlySet<Stage>; penumbra: Penumbra; k: number; shadowSteps: number; shadowOffset: number };

/** What a scene's surfaces are made of (its albedo() and mirrorAt() in GLSL), where the scene has a twin of them. */
export type StageSurfaces = { albedo(p: Vec3): Rgb; mirrorShare(p: Vec3): number };

/** A scene as the renderer draws it: its field and march knobs, how far the sun ray is followed
 * (SHADOW_TMAX), where fog starts (FOG_START), and its surfaces for the materials and reflection stages. */
export type StageScene = { map: Field3; march: MarchOptions; shadowTmax: number; fogStart: number; surfaces?: StageSurfaces };

const LIGHTS = {
    sun: [1.0 * 2.6, 0.72 * 2.6, 0.45 * 2.6] as Rgb,
    sky: [0.30 * 0.55, 0.45 * 0.55, 0.80 * 0.55] as Rgb,
    bounce: [0.3, 0.2, 0.12] as Rgb,
    /** The surface colour before the materials stage. */
    grey: 0.5,
};

/** The hero's scene held still, as Level 4's renderer draws it. */
export function heroStageScene(): StageScene {
    return { map: heroMap(HERO.stillTime), march: HERO.march, shadowTmax: HERO.shadow.tmax, fogStart: HERO.fogStart };
}

/** shadow() in heroShading.glsl: the march toward the sun from just above a hit seen at distance t, by the stages on. */
export function shadowAt(scene: StageScene, p: Vec3, n: Vec3, t: number, knobs: RenderKnobs, visit?: ShadowVisitor): number {
    const stages = withNeeds(knobs.stages);
    if (!stages.has('hardShadow')) return 1;
    const ro = along(p, n, knobs.shadowOffset * surfaceOffset(t));
    const [tmin, tmax] = [knobs.shadowOffset * HERO.shadow.tmin, scene.shadowTmax];
    if (!stages.has('softShadow')) return hardShadow(scene.map, ro, HERO.sunDirection, tmin, tmax, knobs.shadowSteps, visit, { travelled: t, epsilon: scene.march.epsilon });
    const soft = knobs.penumbra === 'improved' ? softShadowImproved : softShadow;
    return soft(scene.map, ro, HERO.sunDirection, tmin, tmax, knobs.k, knobs.shadowSteps, visit);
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

/** fog() in skyFog.glsl: clear up to start, then far things sink into the sky. */
export function fog(color: Rgb, rd: Vec3, t: number, start: number): Rgb {
    const haze = Math.max(t - start, 0);
    const clear = Math.exp(-0.07 * haze * haze);
    const sky = background(rd);
    return color.map((c, i) => sky[i] + (c - sky[i]) * clear) as Rgb;
}

/** toneMap() in toneMap.glsl: the soft shoulder for light brighter than the display. */
export function toneMap(linear: Rgb): Rgb {
    return linear.map((c) => 1 - Math.exp(-1.2 * c)) as Rgb;
}

/** gammaEncode() in gamma.glsl: linear light clipped to [0, 1], then gamma 1/2.2. */
export function gammaEncode(linear: Rgb): Rgb {
    return linear.map((c) => Math.pow(Math.min(Math.max(c, 0), 1), 1 / 2.2)) as Rgb;
}

/** GLSL's reflect(): i mirrored in the plane of unit normal n. */
function reflect(i: Vec3, n: Vec3): Vec3 {
    return sub(i, scale(n, 2 * dot(n, i)));
}

/** highlight() in materials.glsl: the sun's glint toward the eye. */
function highlight(n: Vec3, rd: Vec3, l: Vec3): number {
    return Math.pow(Math.max(dot(reflect(rd, n), l), 0), 40);
}

/** light() in heroShading.glsl: the surface lit by the sun (shadowed), sky and bounce, in its own colour once materials are on. */
function stageLight(scene: StageScene, p: Vec3, n: Vec3, rd: Vec3, t: number, knobs: RenderKnobs, withShadows = true): Rgb {
    const stages = withNeeds(knobs.stages);
    const surfaces = stages.has('materials') ? scene.surfaces : undefined;
    const base: Rgb = surfaces ? surfaces.albedo(p) : [LIGHTS.grey, LIGHTS.grey, LIGHTS.grey];
    const diffuse = lambert(n, HERO.sunDirection);
    const sunlight = withShadows && diffuse > 0 ? diffuse * shadowAt(scene, p, n, t, knobs) : diffuse;
    const openness = withShadows && stages.has('occlusion') ? ambientOcclusion(scene.map, p, n) : 1;
    const skyLight = (0.55 + 0.45 * n[1]) * openness;
    const bounce = Math.min(Math.max(-n[1], 0), 1) * 0.25 * openness;
    const glint = surfaces ? highlight(n, rd, HERO.sunDirection) * sunlight * 0.35 : 0;
    return LIGHTS.sun.map((sun, i) => base[i] * (sun * sunlight + LIGHTS.sky[i] * skyLight + LIGHTS.bounce[i] * bounce) + sun * glint) as Rgb;
}

/** reflection() in reflection.glsl: one more march along the mirrored ray, lit without shadows. */
function stageReflection(scene: StageScene, surfaces: StageSurfaces, p: Vec3, n: Vec3, rd: Vec3, t: number, knobs: RenderKnobs): Rgb {
    const sky = withNeeds(knobs.stages).has('skyFog');
    const rr = reflect(rd, n);
    const ro = along(p, n, surfaceOffset(t));
    let mirrored: Rgb = sky ? background(rr) : [0, 0, 0];
    const r = raymarch(scene.map, ro, rr, scene.march);
    if (r.status === 'hit') {
        const q = along(ro, rr, r.t);
        const lit = stageLight(scene, q, calcNormal(scene.map, q, t + r.t), rr, t + r.t, knobs, false);
        mirrored = sky ? fog(lit, rr, r.t, scene.fogStart) : lit;
    }
    const fresnel = 0.04 + 0.96 * Math.pow(1 - Math.max(-dot(n, rd), 0), 5);
    return mirrored.map((c) => c * fresnel * surfaces.mirrorShare(p)) as Rgb;
}

/** render() then finish() in heroShading.glsl: the display colour along unit rd from ro, by the stages on. */
export function stageColor(scene: StageScene, ro: Vec3, rd: Vec3, knobs: RenderKnobs): Rgb {
    const stages = withNeeds(knobs.stages);
    const march = raymarch(scene.map, ro, rd, scene.march);
    const sky = stages.has('skyFog');
    let color: Rgb;
    if (march.status !== 'hit') color = sky ? background(rd) : [0, 0, 0];
    else {
        const p = along(ro, rd, march.t);
        const n = stages.has('normals') ? calcNormal(scene.map, p, march.t) : ([0, 0, 0] as Vec3);
        if (!stages.has('normals')) color = [1, 1, 1];
        else if (!stages.has('lambert')) color = n.map((x) => 0.5 + 0.5 * x) as Rgb;
        else {
            color = stageLight(scene, p, n, rd, march.t, knobs);
            if (stages.has('reflection') && scene.surfaces) {
                const mirrored = stageReflection(scene, scene.surfaces, p, n, rd, march.t, knobs);
                color = color.map((c, i) => c + mirrored[i]) as Rgb;
            }
        }
        if (sky) color = fog(color, rd, march.t, scene.fogStart);
    }
    return gammaEncode(stages.has('toneMap') ? toneMap(color) : color);
}

/**
 * The renderer's colour at a pixel centre of the hero held still, while materials, reflection and the
 * cost view are off: the silhouette, the normal as a colour, or grey light, with sky and fog and the tone map as switched.
 */
export function plainStageColor(fragCoord: Vec2, resolution: Vec2, knobs: RenderKnobs): Rgb {
    const { ro, rd } = heroPixelRay(fragCoord, resolution);
    return stageColor(heroStageScene(), ro, rd, knobs);
}
