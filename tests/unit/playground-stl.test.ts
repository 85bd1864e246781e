// Marching cubes and the STL writer: meshes of a sphere, a box and a solid cut by the bounds are
// closed (every edge shared by exactly two triangles, once in each direction) and enclose the
// volume they should; the STL holds every triangle with its unit normal, and a print's longest side
// is the length asked for, in millimetres.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { type FieldGrid, type Mesh, marchingCubes, meshVolume } from '../../lib/playground/marching-cubes.ts';
import { binaryStl } from '../../lib/playground/stl.ts';
import { printStl, sizeWords } from '../../lib/playground/stl-print.ts';
import { sdBox, sdSphere } from '../../lib/sdf.ts';
import type { Vec3 } from '../../lib/vec.ts';
import { seededRandom } from '../helpers/random.ts';

function sampled(field: (p: Vec3) => number, n: number, half: number): FieldGrid {
    const values = new Float32Array(n ** 3);
    const at = (i: number) => -half + (2 * half * i) / (n - 1);
    for (let k = 0; k < n; k++) for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) values[(k * n + j) * n + i] = field([at(i), at(j), at(k)]);
    return { values, size: [n, n, n], min: [-half, -half, -half], max: [half, half, half] };
}

/** Directed edges not matched by exactly one opposite edge, or that join a vertex to itself. */
function openEdges(mesh: Mesh): number {
    const directed = new Map<number, number>();
    const t = mesh.triangles;
    for (let n = 0; n < t.length; n += 3) {
        for (let e = 0; e < 3; e++) {
            const key = t[n + e] * 2 ** 32 + t[n + (e + 1) % 3];
            directed.set(key, (directed.get(key) ?? 0) + 1);
        }
    }
    let open = 0;
    for (const [key, count] of directed) {
        const [a, b] = [Math.floor(key / 2 ** 32), key % 2 ** 32];
        if (a === b || count !== 1 || directed.get(b * 2 ** 32 + a) !== 1) open++;
    }
    return open;
}

describe('marching cubes', () => {
    test('every one of the 256 cases, alone and beside random neighbours, gives a closed outward mesh', () => {
        const unit = { min: [0, 0, 0], max: [1, 1, 1] } as const;
        for (let inside = 1; inside < 256; inside++) {
            const values = Float32Array.from({ length: 8 }, (_, c) => ((inside >> c) & 1 ? -1 : 1));
            const mesh = marchingCubes({ values, size: [2, 2, 2], ...unit });
            assert.equal(openEdges(mesh), 0, `case ${inside}`);
            assert.ok(meshVolume(mesh) > 0, `case ${inside} faces inward`);
        }
        // Random signs on a 5³ grid meet every ambiguous face, shared between cells.
        const random = seededRandom(5);
        for (let n = 0; n < 300; n++) {
            const values = Float32Array.from({ length: 125 }, () => random() - 0.5);
            assert.equal(openEdges(marchingCubes({ values, size: [5, 5, 5], ...unit })), 0, `random grid ${n}`);
        }
    });

    test('a sphere at 128³ is closed, faces outward and holds 4/3·π·r³ within 1 %', () => {
        const r = 0.8;
        const mesh = marchingCubes(sampled((p) => sdSphere(p, r), 128, 1));
        assert.equal(openEdges(mesh), 0);
        const exact = (4 / 3) * Math.PI * r ** 3;
        const volume = meshVolume(mesh);
        assert.ok(Math.abs(volume - exact) / exact < 0.01, `volume ${volume} against ${exact}`);
        assert.ok(volume > 0, 'the triangles face inward');
    });

    test('a rotated, off-centre box at 96³ is closed and holds its volume within 1 %', () => {
        const b: Vec3 = [0.5, 0.3, 0.4];
        const [c, s] = [Math.cos(0.5), Math.sin(0.5)];
        const mesh = marchingCubes(sampled((p) => sdBox([c * p[0] + s * p[2] - 0.1, p[1] + 0.05, -s * p[0] + c * p[2]], b), 96, 1));
        assert.equal(openEdges(mesh), 0);
        const exact = 8 * b[0] * b[1] * b[2];
        assert.ok(Math.abs(meshVolume(mesh) - exact) / exact < 0.01, `volume ${meshVolume(mesh)} against ${exact}`);
    });

    test('a solid cut by the bounds is capped there: a half-space gives a closed slab', () => {
        const mesh = marchingCubes(sampled((p) => p[1] - 0.25, 40, 1));
        assert.equal(openEdges(mesh), 0);
        // Below y = 0.25 inside [-1, 1]², capped about a cell past the bounds.
        const volume = meshVolume(mesh);
        assert.ok(volume > 2 * 2 * 1.25 && volume < 2.2 * 2.2 * 1.4, `volume ${volume}`);
    });

    test('two spheres touching diagonally, where faces are ambiguous, stay closed', () => {
        const field = (p: Vec3) => Math.min(sdSphere([p[0] - 0.31, p[1] - 0.31, p[2]], 0.3), sdSphere([p[0] + 0.31, p[1] + 0.31, p[2]], 0.3));
        for (const n of [17, 23, 31]) assert.equal(openEdges(marchingCubes(sampled(field, n, 1))), 0, `${n}³`);
    });

    test('a malformed grid is refused', () => {
        assert.throws(() => marchingCubes({ values: new Float32Array(7), size: [2, 2, 2], min: [0, 0, 0], max: [1, 1, 1] }), RangeError);
        assert.throws(() => marchingCubes({ values: new Float32Array(8), size: [2, 2, 2], min: [0, 0, 0], max: [1, 0, 1] }), RangeError);
    });
});

describe('binary STL', () => {
    test('holds every triangle with its unit normal and corners, 50 bytes each', () => {
        const mesh = marchingCubes(sampled((p) => sdSphere(p, 0.7), 24, 1));
        const stl = binaryStl(mesh);
        const view = new DataView(stl);
        const count = mesh.triangles.length / 3;
        assert.equal(stl.byteLength, 84 + 50 * count);
        assert.equal(view.getUint32(80, true), count);
        assert.match(new TextDecoder().decode(new Uint8Array(stl, 0, 26)), /^Signed Distance playground/);
        for (const n of [0, Math.floor(count / 2), count - 1]) {
            const at = 84 + 50 * n;
            const normal = [0, 1, 2].map((a) => view.getFloat32(at + 4 * a, true));
            const first = [0, 1, 2].map((a) => view.getFloat32(at + 12 + 4 * a, true));
            assert.ok(Math.abs(Math.hypot(...normal) - 1) < 1e-5);
            // On a sphere at the origin an outward normal points away from the centre.
            assert.ok(normal[0] * first[0] + normal[1] * first[1] + normal[2] * first[2] > 0);
            assert.deepEqual(first, [...mesh.positions.subarray(mesh.triangles[3 * n] * 3, mesh.triangles[3 * n] * 3 + 3)]);
        }
    });

    /** The bounding box's sides of the corners written in the STL file. */
    function writtenSize(stl: ArrayBuffer): number[] {
        const view = new DataView(stl);
        const min = [Infinity, Infinity, Infinity];
        const max = [-Infinity, -Infinity, -Infinity];
        for (let n = 0; n < view.getUint32(80, true); n++) {
            for (let corner = 0; corner < 3; corner++) {
                for (let axis = 0; axis < 3; axis++) {
                    const x = view.getFloat32(84 + 50 * n + 12 + 12 * corner + 4 * axis, true);
                    min[axis] = Math.min(min[axis], x);
                    max[axis] = Math.max(max[axis], x);
                }
            }
        }
        return max.map((x, axis) => x - min[axis]);
    }

    test('a print’s longest side is the length asked for, in millimetres, and the other sides keep their proportion', () => {
        const sphere = printStl(sampled((p) => sdSphere(p, 1), 48, 1.2), 50);
        const written = writtenSize(sphere.stl);
        assert.ok(Math.abs(Math.max(...written) - 50) < 1e-4, `${written}`);
        assert.deepEqual(sphere.size.map((x) => Math.round(x * 1e3) / 1e3), written.map((x) => Math.round(x * 1e3) / 1e3));
        assert.equal(sizeWords(sphere.size), '50 × 50 × 50 mm');
        // A box 1.2 × 0.6 × 0.3 sampled on nodes 0.05 apart: its surface falls on the nodes' planes.
        const box = printStl(sampled((p) => sdBox(p, [0.6, 0.3, 0.15]), 49, 1.2), 80);
        assert.ok(Math.abs(Math.max(...writtenSize(box.stl)) - 80) < 1e-4);
        assert.equal(sizeWords(box.size), '80 × 40 × 20 mm');
    });

    test('an empty mesh makes an empty print of no size', () => {
        const empty = printStl(sampled(() => 1, 8, 1), 50); // outside everywhere: no surface
        assert.equal(empty.stl.byteLength, 84);
        assert.deepEqual(empty.size, [0, 0, 0]);
    });
});
