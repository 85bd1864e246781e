// Times the STL export in Node: a sphere-and-torus field sampled on 64³, 128³ and 192³ grids,
// meshed by marching cubes and written as binary STL: the markdown of bench/STL.md, which
// npm run bench writes, or node scripts/bench-stl.mjs alone.
import { cpus } from 'node:os';
import { type FieldGrid, marchingCubes } from '../../lib/playground/marching-cubes.ts';
import { binaryStl } from '../../lib/playground/stl.ts';
import { sdSphere, sdTorus } from '../../lib/sdf.ts';

const SIZES = [64, 128, 192];
const RUNS = 3;

function sampled(n: number): FieldGrid {
    const values = new Float32Array(n ** 3);
    const at = (i: number) => -1.2 + (2.4 * i) / (n - 1);
    for (let k = 0; k < n; k++) {
        for (let j = 0; j < n; j++) {
            for (let i = 0; i < n; i++) {
                const p: [number, number, number] = [at(i), at(j), at(k)];
                values[(k * n + j) * n + i] = Math.min(sdSphere(p, 0.6), sdTorus(p, 0.85, 0.18));
            }
        }
    }
    return { values, size: [n, n, n], min: [-1.2, -1.2, -1.2], max: [1.2, 1.2, 1.2] };
}

const median = (xs: number[]) => xs.slice().sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** Measures every grid size and returns bench/STL.md's text. */
export function stlReport(): string {
    const rows = SIZES.map((n) => {
        const grid = sampled(n);
        const mesh: number[] = [];
        const cpu: number[] = [];
        const write: number[] = [];
        let triangles = 0;
        let bytes = 0;
        for (let run = 0; run < RUNS; run++) {
            const c0 = process.cpuUsage();
            const t0 = performance.now();
            const result = marchingCubes(grid);
            const t1 = performance.now();
            const c1 = process.cpuUsage(c0);
            bytes = binaryStl(result).byteLength;
            const t2 = performance.now();
            mesh.push(t1 - t0);
            cpu.push((c1.user + c1.system) / 1000);
            write.push(t2 - t1);
            triangles = result.triangles.length / 3;
        }
        const row = `| ${n}³ | ${triangles.toLocaleString('en')} | ${(bytes / 1e6).toFixed(1)} MB | ${median(mesh).toFixed(0)} ms | ${median(cpu).toFixed(0)} ms | ${median(write).toFixed(0)} ms |`;
        console.log(row);
        return row;
    });

    return `# STL export timings

Marching cubes (\`lib/playground/marching-cubes.ts\`) and the binary STL writer (\`lib/playground/stl.ts\`)
on a sphere and a torus, min(sdSphere(p, 0.6), sdTorus(p, 0.85, 0.18)), sampled on n³ nodes over
[−1.2, 1.2]³; the median of ${RUNS} runs in Node ${process.version} on ${cpus()[0]?.model ?? 'an unknown CPU'}
(${cpus().length} cores, shared with other work while it ran, so the CPU time the process used is
given beside the wall-clock time). Sampling the grid is not timed: in the
playground the GPU does it. Written by \`scripts/bench/stl.ts\` (\`npm run bench\`, or \`node scripts/bench-stl.mjs\` alone).

| grid | triangles | STL | marching cubes (wall) | marching cubes (CPU) | STL writer (wall) |
| --- | --- | --- | --- | --- | --- |
${rows.join('\n')}
`;
}
