// The renderer's stages in the order Level 4 switches them on, what each needs beneath it, and the
// program for a set of them: shaders/scenes/renderer.frag pruned to the stages that are on.
import type { Defines } from '../glsl/compose.ts';
import type { LinkedShader } from '../glsl/link.ts';
import { pruneFeatures } from '../glsl/prune.ts';

export const STAGES = ['normals', 'lambert', 'hardShadow', 'softShadow', 'occlusion', 'materials', 'reflection', 'skyFog', 'toneMap'] as const;
export type Stage = (typeof STAGES)[number];

/** Each stage's #define in shaders/render/heroShading.glsl. */
export const STAGE_DEFINES: Record<Stage, string> = {
    normals: 'STAGE_NORMALS',
    lambert: 'STAGE_LAMBERT',
    hardShadow: 'STAGE_HARD_SHADOW',
    softShadow: 'STAGE_SOFT_SHADOW',
    occlusion: 'STAGE_OCCLUSION',
    materials: 'STAGE_MATERIALS',
    reflection: 'STAGE_REFLECTION',
    skyFog: 'STAGE_SKY_FOG',
    toneMap: 'STAGE_TONE_MAP',
};

/** What a stage cannot do without: the same chain as the #defines at the top of heroShading.glsl. */
export const STAGE_NEEDS: Record<Stage, readonly Stage[]> = {
    normals: [],
    lambert: ['normals'],
    hardShadow: ['lambert'],
    softShadow: ['hardShadow'],
    occlusion: ['lambert'],
    materials: ['lambert'],
    reflection: ['lambert'],
    skyFog: [],
    toneMap: [],
};

/** The stages on, with everything they need. */
export function withNeeds(on: Iterable<Stage>): Set<Stage> {
    const all = new Set<Stage>();
    const add = (stage: Stage) => {
        if (all.has(stage)) return;
        all.add(stage);
        STAGE_NEEDS[stage].forEach(add);
    };
    [...on].forEach(add);
    return all;
}

/** The stages that take part in the picture: switched on, with everything they need switched on too. */
export function activeStages(on: ReadonlySet<Stage>): Set<Stage> {
    const active = new Set<Stage>();
    // A stage's needs come before it in STAGES, so one pass in order sees them decided.
    for (const stage of STAGES) if (on.has(stage) && STAGE_NEEDS[stage].every((need) => active.has(need))) active.add(stage);
    return active;
}

/** The first stage this one needs, directly or not, that is switched off: what a switched-on stage waits for. */
export function waitsFor(stage: Stage, on: ReadonlySet<Stage>): Stage | null {
    return STAGES.find((need) => need !== stage && withNeeds([stage]).has(need) && !on.has(need)) ?? null;
}

export type Penumbra = 'classic' | 'improved';

/** The switches the renderer decides in its source, rather than leaving to the driver. */
const DECIDED = new Set([...Object.values(STAGE_DEFINES), 'PENUMBRA_IMPROVED', 'COST_VIEW']);

/** Each scene's pruned programs by the switches on: the same switches give the same object, which
 * the widgets' program cache knows by identity, so a frame neither prunes nor compiles again. */
const pruned = new WeakMap<LinkedShader, Map<string, LinkedShader>>();

function prunedFor(scene: LinkedShader, names: ReadonlySet<string>): LinkedShader {
    let byNames = pruned.get(scene);
    if (!byNames) pruned.set(scene, (byNames = new Map()));
    const key = [...names].sort().join(' ');
    let program = byNames.get(key);
    if (!program) byNames.set(key, (program = pruneFeatures(scene, DECIDED, names)));
    return program;
}

/**
 * The renderer's program for these stages: a stage that is off is absent from the source. The
 * switches that are on are also defined, for the conditionals the driver still decides (`#if defined(…)`).
 */
export function stageProgram(scene: LinkedShader, on: Iterable<Stage>, options: { penumbra: Penumbra; costView: boolean }): { scene: LinkedShader; defines: Defines } {
    const names = new Set([...withNeeds(on)].map((stage) => STAGE_DEFINES[stage]));
    if (options.penumbra === 'improved' && names.has('STAGE_SOFT_SHADOW')) names.add('PENUMBRA_IMPROVED');
    if (options.costView) names.add('COST_VIEW');
    return { scene: prunedFor(scene, names), defines: Object.fromEntries([...names].map((name) => [name, true])) };
}
