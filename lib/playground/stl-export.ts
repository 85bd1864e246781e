// The STL export: a sampled field's surface as a binary STL of the print's size, meshed on the main
// thread when the grid is small and in a worker (lib/playground/stl-worker.ts, bundled as its own script) when it is large.
import { type FieldGrid, checkGrid } from './marching-cubes.ts';
import { type Size, printStl } from './stl-print.ts';
import type { StlAnswer, StlJob } from './stl-worker.ts';

/** Grids of up to this many nodes are meshed in place: about 0.15 s of CPU in Node (bench/STL.md). */
export const IN_PLACE_NODES = 64 ** 3;

/**
 * The STL of the grid's surface, its longest side `side` millimetres, and the print's size. A grid
 * sent to the worker gives it its buffer: `grid.values` is empty afterwards.
 */
export function exportStl(grid: FieldGrid, side: number, workerUrl: URL | null): Promise<{ stl: ArrayBuffer; size: Size }> {
    checkGrid(grid);
    if (grid.values.length <= IN_PLACE_NODES || workerUrl === null || typeof Worker === 'undefined') {
        return Promise.resolve().then(() => printStl(grid, side));
    }
    return new Promise((resolve, reject) => {
        const worker = new Worker(workerUrl, { type: 'module' });
        worker.addEventListener('message', (event: MessageEvent<StlAnswer>) => {
            worker.terminate();
            if (event.data.ok) resolve({ stl: event.data.stl, size: event.data.size });
            else reject(new Error(event.data.message));
        });
        worker.addEventListener('error', (event) => {
            worker.terminate();
            reject(new Error(`the STL worker failed: ${event.message}`));
        });
        const job: StlJob = { grid, side };
        worker.postMessage(job, [grid.values.buffer]);
    });
}
