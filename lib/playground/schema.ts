// The playground's own knobs: the orbit camera around the origin, the renderer's stages (Level 4's,
// all on to start), the cost view and the clock of u_time. The reader's sliders come from their code (sliders.ts); the
// march knobs are the renderer's, fixed here.
import type { Schema } from '../state.ts';
import { formatFixed } from '../format.ts';
import type { MarchOptions } from '../march.ts';
import { stageFields } from '../scenes/renderer.ts';

export const PLAYGROUND = {
    march: { maxSteps: 160, epsilon: 5e-4, far: 30 } satisfies MarchOptions,
    /** The STL export samples this cube around the origin: [−extent, extent]³. */
    stlExtent: 1.6,
    stlGrids: [64, 96, 128, 160, 192],
    /** u_time loops over this many seconds, as on the landing page's picture. */
    period: 24,
};

export const PLAYGROUND_SCHEMA = {
    yaw: { kind: 'number', min: -Math.PI, max: Math.PI, default: 0.55 },
    pitch: { kind: 'number', min: -1.45, max: 1.45, default: 0.38 },
    distance: { kind: 'number', min: 1, max: 12, default: 4.2, label: 'camera distance', description: 'distance of the camera from the origin it looks at', step: 0.05, format: formatFixed(2) },
    ...stageFields(true),
    stepCost: { kind: 'boolean', default: false, label: 'cost view (evaluations per pixel)' },
    time: { kind: 'number', min: 0, max: PLAYGROUND.period, default: 0, label: 'u_time', description: 'time in seconds, looping', step: 0.05, format: (s: number) => `${s.toFixed(1)} s` },
    paused: { kind: 'boolean', default: false },
} satisfies Schema;
