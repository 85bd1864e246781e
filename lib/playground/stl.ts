// Binary STL: an 80-byte header, the triangle count, then per triangle its unit normal, three
// corners (float32, little-endian) and a zero attribute word: 50 bytes each.
import type { Mesh } from './marching-cubes.ts';

export function binaryStl(mesh: Mesh, title = 'Signed Distance playground'): ArrayBuffer {
    const count = mesh.triangles.length / 3;
    const buffer = new ArrayBuffer(84 + 50 * count);
    const view = new DataView(buffer);
    const header = new TextEncoder().encode(title.slice(0, 80));
    new Uint8Array(buffer, 0, 80).set(header.subarray(0, 80));
    view.setUint32(80, count, true);
    const p = mesh.positions;
    let at = 84;
    for (let n = 0; n < mesh.triangles.length; n += 3) {
        const [a, b, c] = [mesh.triangles[n] * 3, mesh.triangles[n + 1] * 3, mesh.triangles[n + 2] * 3];
        const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
        const v = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
        const normal = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        const length = Math.hypot(...normal) || 1;
        for (const x of normal) at = put(view, at, x / length);
        for (const corner of [a, b, c]) for (let axis = 0; axis < 3; axis++) at = put(view, at, p[corner + axis]);
        view.setUint16(at, 0, true);
        at += 2;
    }
    return buffer;
}

function put(view: DataView, at: number, x: number): number {
    view.setFloat32(at, x, true);
    return at + 4;
}
