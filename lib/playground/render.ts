// Twin of shaders/playground/render.glsl: the playground's picture of a field in float64, pixel by
// pixel, drawn by the twin of Level 4's renderer (lib/render/shading.ts) with the stages on (the still
// without WebGL2, and the reference its GPU picture is checked against).
import { pinholeRay } from '../camera.ts';
import { type RenderKnobs, type StageScene, type StageSurfaces, stageColor } from '../render/shading.ts';
import type { Stage } from '../render/stages.ts';
import { SOFT_SHADOW_STEPS, type Field3 } from '../light.ts';
import { HERO } from '../scenes/hero.ts';
import { type Vec2, type Vec3, length, sub } from '../vec.ts';
import { PLAYGROUND } from './schema.ts';

const FOCAL = 1.8;
/** SHADOW_TMAX in render.glsl: the reader's scene may reach further than the hero's shapes. */
const SHADOW_TMAX = 12;

/** albedo() and mirrorAt() in render.glsl: one warm clay, mirroring a little, unless the reader's code colours its surfaces. */
const CLAY: StageSurfaces = { albedo: () => [0.72, 0.66, 0.58], mirrorShare: () => 0.6 };

/** The renderer's knobs as the playground sets them: the stages on, and heroShading.glsl's own shadow defaults. */
export function playgroundKnobs(stages: ReadonlySet<Stage>): RenderKnobs {
    return { stages, penumbra: 'classic', k: HERO.shadow.k, shadowSteps: SOFT_SHADOW_STEPS, shadowOffset: 1 };
}

export function playgroundRay(fragCoord: Vec2, resolution: Vec2, eye: Vec3, target: Vec3): Vec3 {
    const shorter = Math.min(...resolution);
    return pinholeRay(sub(target, eye), [(2 * fragCoord[0] - resolution[0]) / shorter, (2 * fragCoord[1] - resolution[1]) / shorter], FOCAL);
}

export function playgroundPixel(map: Field3, fragCoord: Vec2, resolution: Vec2, eye: Vec3, target: Vec3, stages: ReadonlySet<Stage>, albedo = CLAY.albedo) {
    // The fog starts just behind the point the camera looks at.
    const scene: StageScene = { map, march: PLAYGROUND.march, shadowTmax: SHADOW_TMAX, fogStart: length(sub(eye, target)) + 0.3, surfaces: { ...CLAY, albedo } };
    return stageColor(scene, eye, playgroundRay(fragCoord, resolution, eye, target), playgroundKnobs(stages));
}
