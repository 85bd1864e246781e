// The STL export: a sampled field's surface as a binary STL, meshed on the main thread when the
// grid is small and in a worker (lib/playground/stl-worker.ts, bundled as its own script) when it is large.
import { type FieldGrid, checkGrid, marchingCubes } from './marching-cubes.ts';
import { binaryStl } from './stl.ts';
import type { StlAnswer } from './stl-worker.ts';

/** Grids of up to this many nodes are meshed in place: about 0.15 s of CPU in Node (bench/STL.md). */
export const IN_PLACE_NODES = 64 ** 3;

/** The STL of the grid's surface. A grid sent to the worker gives it its buffer: `grid.values` is empty afterwards. */
export function exportStl(grid: FieldGrid, workerUrl: URL | null): Promise<ArrayBuffer> {
    checkGrid(grid);
    if (grid.values.length <= IN_PLACE_NODES || workerUrl === null || typeof Worker === 'undefined') {
        return Promise.resolve().then(() => binaryStl(marchingCubes(grid)));
    }
    return new Promise((resolve, reject) => {
        const worker = new Worker(workerUrl, { type: 'module' });
        worker.addEventListener('message', (event: MessageEvent<StlAnswer>) => {
            worker.terminate();
            if (event.data.ok) resolve(event.data.stl);
            else reject(new Error(event.data.message));
        });
        worker.addEventListener('error', (event) => {
            worker.terminate();
            reject(new Error(`the STL worker failed: ${event.message}`));
        });
        worker.postMessage(grid, [grid.values.buffer]);
    });
}
