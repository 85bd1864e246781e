// The renderer's state (Level 4's showpiece): which stages are on, the shadow knobs, the cost view
// and the probed pixel (in screen coordinates, so a permalink finds the same spot at any size).
import { STAGES, type Stage, activeStages } from '../render/stages.ts';
import type { Schema, StateOf } from '../state.ts';
import { formatFixed, formatInteger } from '../format.ts';

/** One switch per stage, all off or all on: the renderer starts from the silhouette, the playground from the whole renderer. */
export function stageFields(on: boolean) {
    return Object.fromEntries(STAGES.map((stage) => [stage, { kind: 'boolean', default: on }])) as Record<Stage, { kind: 'boolean'; default: boolean }>;
}

export const RENDERER_SCHEMA = {
    ...stageFields(false),
    penumbra: {
        kind: 'choice', options: ['classic', 'improved'] as const, default: 'classic' as 'classic' | 'improved',
        label: 'penumbra', optionLabels: { classic: 'classic k·d/t', improved: 'improved' },
    },
    k: { kind: 'number', min: 2, max: 128, default: 10, label: 'k', description: 'soft shadow hardness k', step: 0.01, scale: 'log', format: formatFixed(1) },
    shadowSteps: {
        kind: 'number', min: 4, max: 128, default: 48, integer: true,
        label: 'SHADOW_STEPS', description: 'steps of the shadow march', step: 1, format: formatInteger,
    },
    shadowOffset: {
        kind: 'number', min: 0.01, max: 4, default: 1, label: 'start offset', scale: 'log',
        description: 'shadow march start offset, in units of the hero’s: 0.002·(1 + t) along the normal, then 0.02 toward the sun', step: 0.02, format: (x: number) => `${x.toFixed(2)} ×`,
    },
    costView: { kind: 'boolean', default: false, label: 'cost view (evaluations per pixel)' },
    // A point on the floor half in the shapes' penumbra: the soft shadow's story in one pixel.
    probeX: { kind: 'number', min: -2.5, max: 2.5, default: 0.34 },
    probeY: { kind: 'number', min: -1, max: 1, default: -0.54 },
} satisfies Schema;

export type RendererState = StateOf<typeof RENDERER_SCHEMA>;

/** The stages switched on, the reader's choice, kept while a stage they need is off. */
export function switchedOn(state: Readonly<Record<Stage, boolean>>): Set<Stage> {
    return new Set(STAGES.filter((stage) => state[stage]));
}

/** The stages the picture is drawn with: those switched on whose needs are all switched on. */
export function stagesOf(state: Readonly<Record<Stage, boolean>>): Set<Stage> {
    return activeStages(switchedOn(state));
}
