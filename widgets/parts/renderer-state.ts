// The renderer's probed pixel: from screen coordinates to a pixel centre and back, and its readout.
import type { Probe } from '../../lib/render/probe.ts';
import type { RendererState } from '../../lib/scenes/renderer.ts';
import type { Vec2 } from '../../lib/vec.ts';

/** Screen coordinates kept to 1e-4: a value a hair from zero is written as zero. */
export function roundScreen(x: number): number {
    return Math.round(x * 1e4) / 1e4 || 0;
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
