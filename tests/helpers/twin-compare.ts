// Pieces of every GPU-against-twin comparison: which pixels sit on a border (masked, since float32
// and float64 may fall on either side of it) and how one pixel's march agrees with the twin's.
import { MARCH_STATUS_BY_CODE, type MarchResult } from '../../lib/march.ts';

/** Whether one of the four neighbours of (x, y) in a width × height grid `differs` from it. */
export function onBorder(width: number, height: number, x: number, y: number, differs: (nx: number, ny: number) => boolean): boolean {
    return [[x - 1, y], [x + 1, y], [x, y - 1], [x, y + 1]].some(([nx, ny]) => nx >= 0 && ny >= 0 && nx < width && ny < height && differs(nx, ny));
}

export type MarchAgreement = { status: boolean; hit: boolean; depth: boolean; steps: boolean };

/**
 * The GPU's march at a pixel (its t, steps and status code) against the twin's: the same status, the
 * same hit or not, t within 2ε·t + 1e-4 (the hit tolerance, relative, plus float32 rounding), and
 * the step count within one.
 */
export function marchAgreement(t: number, steps: number, code: number, twin: MarchResult, epsilon: number): MarchAgreement {
    const status = MARCH_STATUS_BY_CODE[code];
    return {
        status: status === twin.status,
        hit: (status === 'hit') === (twin.status === 'hit'),
        depth: Math.abs(t - twin.t) <= 2 * epsilon * twin.t + 1e-4,
        steps: Math.abs(steps - twin.steps) <= 1,
    };
}
