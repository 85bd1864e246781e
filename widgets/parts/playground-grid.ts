// The STL export's samples: map() at every node of an n³ grid over the cube [−extent, extent]³,
// one z slice per float render on the GPU, with a pause now and then so the progress bar moves.
import type { FieldGrid } from '../../lib/playground/marching-cubes.ts';
import type { PixelReadback } from '../base/offscreen.ts';
import { PLAYGROUND } from '../../lib/playground/schema.ts';

export type GridSampler = { gridZ: number; renderPixels(width: number, height: number, options: { float: boolean; defines: Record<string, boolean> }): PixelReadback };

const SLICES_PER_PAUSE = 8;

export async function sampleGrid(widget: GridSampler, n: number, progress: (share: number) => void): Promise<FieldGrid> {
    const e = PLAYGROUND.stlExtent;
    const values = new Float32Array(n ** 3);
    for (let k = 0; k < n; k++) {
        widget.gridZ = -e + (2 * e * k) / (n - 1);
        const { data } = widget.renderPixels(n, n, { float: true, defines: { STL_SAMPLE: true } });
        for (let node = 0; node < n * n; node++) values[k * n * n + node] = data[4 * node];
        if (k % SLICES_PER_PAUSE === SLICES_PER_PAUSE - 1) {
            progress((k + 1) / n);
            await new Promise((resolve) => setTimeout(resolve, 0));
        }
    }
    progress(1);
    return { values, size: [n, n, n], min: [-e, -e, -e], max: [e, e, e] };
}
