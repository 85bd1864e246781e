// The STL export's test page (tests/pages/stl.html): meshes a sphere sampled on an n³ grid through
// exportStl at a longest side of 50 mm, with the worker or without, and reports what it made, its
// size and whether a worker ran.
import { exportStl } from '../../lib/playground/stl-export.ts';
import type { FieldGrid } from '../../lib/playground/marching-cubes.ts';

declare global {
    interface Window {
        sphereStl: (n: number, withWorker: boolean) => Promise<{ bytes: number[]; length: number; size: number[]; workers: number; detached: boolean }>;
    }
}

let workers = 0;
const PlatformWorker = window.Worker;
window.Worker = class extends PlatformWorker {
    constructor(url: string | URL, options?: WorkerOptions) {
        super(url, options);
        workers++;
    }
};

window.sphereStl = async (n, withWorker) => {
    const values = new Float32Array(n ** 3);
    const at = (i: number) => -1 + (2 * i) / (n - 1);
    for (let k = 0; k < n; k++) for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) values[(k * n + j) * n + i] = Math.hypot(at(i), at(j), at(k)) - 0.7;
    const grid: FieldGrid = { values, size: [n, n, n], min: [-1, -1, -1], max: [1, 1, 1] };
    const before = workers;
    const { stl, size } = await exportStl(grid, 50, withWorker ? new URL('stl-worker.js', location.href) : null);
    // A digest of the file: its length and every 97th byte, enough to tell two meshes apart.
    const bytes = [...new Uint8Array(stl)].filter((_, i) => i % 97 === 0);
    return { bytes, length: stl.byteLength, size, workers: workers - before, detached: values.length === 0 };
};
