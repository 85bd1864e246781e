// Marching cubes over a sampled field: the surface where the field crosses zero, as an indexed
// triangle mesh. The grid is treated as padded with outside samples, so the mesh is always
// closed: a solid that reaches the bounds is capped there, which is what a printer needs.
import { CASES, CORNERS, EDGES } from './marching-cubes-tables.ts';

/** Samples of a field at the nodes of a regular grid: x fastest, then y, then z. */
export type FieldGrid = {
    values: Float32Array;
    size: readonly [number, number, number];
    /** The positions of the first and last nodes along each axis. */
    min: readonly [number, number, number];
    max: readonly [number, number, number];
};

export type Mesh = {
    /** Three floats per vertex. */
    positions: Float32Array;
    /** Three vertex indices per triangle, counter-clockwise seen from outside (the field's positive side). */
    triangles: Uint32Array;
};

export function checkGrid(grid: FieldGrid): void {
    const [nx, ny, nz] = grid.size;
    if (![nx, ny, nz].every((n) => Number.isInteger(n) && n >= 2)) throw new RangeError(`a grid needs at least 2 nodes per axis, not ${grid.size.join(' × ')}`);
    if (grid.values.length !== nx * ny * nz) throw new RangeError(`${grid.values.length} samples for a ${nx} × ${ny} × ${nz} grid`);
    if (![0, 1, 2].every((a) => grid.max[a] > grid.min[a])) throw new RangeError('each axis needs max above min');
}

export function marchingCubes(grid: FieldGrid): Mesh {
    checkGrid(grid);
    const [nx, ny, nz] = grid.size;
    const step = [0, 1, 2].map((a) => (grid.max[a] - grid.min[a]) / (grid.size[a] - 1));
    // The padding is one cell outside and counts as outside by about a cell; so does NaN.
    const outside = Math.min(...step);
    const sample = (i: number, j: number, k: number) => {
        if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return outside;
        return grid.values[(k * ny + j) * nx + i];
    };
    const positions: number[] = [];
    const triangles: number[] = [];
    // One vertex per crossed grid edge, shared by the cells around it: key = node index · 3 + axis.
    const vertexOf = new Map<number, number>();
    const px = nx + 2, py = ny + 2;
    const corner = new Float64Array(8);
    // This cell's vertex on each crossed edge, shared with the cells around that edge.
    const edgeVertices = (i: number, j: number, k: number): number[] => EDGES.map(([from, to], e) => {
        if ((corner[from] < 0) === (corner[to] < 0)) return -1;
        const axis = e >> 2;
        const [dx, dy, dz] = CORNERS[from];
        const key = (((k + dz + 1) * py + (j + dy + 1)) * px + (i + dx + 1)) * 3 + axis;
        let vertex = vertexOf.get(key);
        if (vertex === undefined) {
            vertex = positions.length / 3;
            vertexOf.set(key, vertex);
            const t = corner[from] / (corner[from] - corner[to]);
            const node = [i + dx, j + dy, k + dz];
            node[axis] += t;
            positions.push(...node.map((n, a) => grid.min[a] + n * step[a]));
        }
        return vertex;
    });

    // Corner c of the cell at node n is node n + offset[c]; cells on the padding ask sample() instead.
    const offset = CORNERS.map(([dx, dy, dz]) => (dz * ny + dy) * nx + dx);
    for (let k = -1; k < nz; k++) {
        for (let j = -1; j < ny; j++) {
            for (let i = -1; i < nx; i++) {
                const padded = i < 0 || j < 0 || k < 0 || i === nx - 1 || j === ny - 1 || k === nz - 1;
                const node = (k * ny + j) * nx + i;
                let inside = 0;
                for (let c = 0; c < 8; c++) {
                    const v = padded ? sample(i + CORNERS[c][0], j + CORNERS[c][1], k + CORNERS[c][2]) : grid.values[node + offset[c]];
                    corner[c] = v === v ? v : outside;
                    if (v < 0) inside |= 1 << c;
                }
                const cut = CASES[inside];
                if (cut.length === 0) continue;
                const cellVertex = edgeVertices(i, j, k);
                for (const e of cut) triangles.push(cellVertex[e]);
            }
        }
    }
    return { positions: new Float32Array(positions), triangles: new Uint32Array(triangles) };
}

/** The volume a closed, outward-facing mesh encloses (the divergence theorem over its triangles). */
export function meshVolume(mesh: Mesh): number {
    const { positions: v, triangles: t } = mesh;
    let sum = 0;
    for (let n = 0; n < t.length; n += 3) {
        const [a, b, c] = [t[n] * 3, t[n + 1] * 3, t[n + 2] * 3];
        sum += v[a] * (v[b + 1] * v[c + 2] - v[b + 2] * v[c + 1])
            - v[a + 1] * (v[b] * v[c + 2] - v[b + 2] * v[c])
            + v[a + 2] * (v[b] * v[c + 1] - v[b + 1] * v[c]);
    }
    return sum / 6;
}
