// The renderer's state: which stages are on, the shadow knobs, the cost view and the probed pixel
// (in screen coordinates, so a permalink finds the same spot at any size), and the probe's readout.
import { STAGES, type Stage } from '../../lib/render/stages.ts';
import type { Probe } from '../../lib/render/probe.ts';
import type { Schema, StateOf } from '../../lib/state.ts';
import type { Vec2 } from '../../lib/vec.ts';

const stageFields = Object.fromEntries(STAGES.map((stage) => [stage, { kind: 'boolean', default: false }])) as Record<Stage, { kind: 'boolean'; default: boolean }>;

export const RENDERER_SCHEMA = {
    ...stageFields,
    penumbra: { kind: 'choice', options: ['classic', 'improved'] as const, default: 'classic' as 'classic' | 'improved' },
    k: { kind: 'number', min: 2, max: 128, default: 10 },
    shadowSteps: { kind: 'number', min: 4, max: 128, default: 48, integer: true },
    shadowOffset: { kind: 'number', min: 0, max: 3, default: 1 },
    costView: { kind: 'boolean', default: false },
    // A point on the floor half in the shapes' penumbra: the soft shadow's story in one pixel.
    probeX: { kind: 'number', min: -2.5, max: 2.5, default: 0.34 },
    probeY: { kind: 'number', min: -1, max: 1, default: -0.54 },
} satisfies Schema;

export type RendererState = StateOf<typeof RENDERER_SCHEMA>;

export function stagesOf(state: RendererState): Set<Stage> {
    return new Set(STAGES.filter((stage) => state[stage]));
}

/** Screen coordinates kept to 1e-4: a value a hair from zero is written as zero. */
export function roundScreen(x: number): number {
    return Math.round(x * 1e4) / 1e4 || 0;
}

/** The drawing buffer's size for this canvas and scale, as the base sizes it. */
export function bufferSize(canvas: HTMLCanvasElement, resolutionScale: number): Vec2 {
    const ratio = (window.devicePixelRatio || 1) * resolutionScale;
    return [Math.max(1, Math.round((canvas.clientWidth || 850) * ratio)), Math.max(1, Math.round((canvas.clientHeight || 426) * ratio))];
}

/** The centre of the pixel nearest the probed point on a drawing buffer of this size (GL convention, y up). */
export function probeFragCoord(state: RendererState, resolution: Vec2): Vec2 {
    const shorter = Math.min(resolution[0], resolution[1]);
    const pixel = (uv: number, size: number) => Math.min(size - 1, Math.max(0, Math.floor((uv * shorter + size) / 2))) + 0.5;
    return [pixel(state.probeX, resolution[0]), pixel(state.probeY, resolution[1])];
}

/** The screen coordinates of a pixel centre. */
export function screenOf(fragCoord: Vec2, resolution: Vec2): Vec2 {
    const shorter = Math.min(resolution[0], resolution[1]);
    return [roundScreen((2 * fragCoord[0] - resolution[0]) / shorter), roundScreen((2 * fragCoord[1] - resolution[1]) / shorter)];
}

export function probeReadout(probe: Probe): string {
    const { march, hit } = probe;
    if (!hit) return `The ray ${march.status === 'miss' ? 'escapes to the sky' : 'runs out of steps'} after ${march.steps} steps, at t = ${march.t.toFixed(2)}.`;
    const parts = [`Hit at t = ${march.t.toFixed(3)} after ${march.steps} steps.`];
    const shadow = hit.shadow;
    if (shadow) {
        const closest = shadow.closest ? `, closest approach d/t = ${shadow.closest.ratio.toFixed(3)} at t = ${shadow.closest.t.toFixed(2)}` : '';
        parts.push(`Shadow march: ${shadow.visits.length} steps${closest}; sunlight let through ${shadow.value.toFixed(3)}.`);
    }
    if (hit.occlusion !== null) parts.push(`Occlusion: ${hit.occlusion.toFixed(3)} of the sky is open.`);
    return parts.join(' ');
}
