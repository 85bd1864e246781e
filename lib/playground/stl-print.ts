// A print of the right size: slicers read STL in millimetres, where the playground's units would
// make a unit sphere 2 mm wide. The mesh is scaled about the origin so that the longest side of its
// bounding box is the length the reader asks for, then written as binary STL.
import { type FieldGrid, type Mesh, marchingCubes } from './marching-cubes.ts';
import { binaryStl } from './stl.ts';

export type Size = [number, number, number];

/** A print's longest side by default, in millimetres, and the range the export takes. */
export const PRINT_SIDE = { default: 50, min: 1, max: 1000 };

/** The sides of the mesh's bounding box; zero for an empty mesh. */
export function boundingSize(positions: Float32Array): Size {
    if (positions.length === 0) return [0, 0, 0];
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < positions.length; i++) {
        const axis = i % 3;
        min[axis] = Math.min(min[axis], positions[i]);
        max[axis] = Math.max(max[axis], positions[i]);
    }
    return [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
}

/** The mesh scaled about the origin so that its bounding box's longest side is `side` long; an empty mesh stays as it is. */
export function scaledToSide(mesh: Mesh, side: number): { mesh: Mesh; size: Size } {
    const size = boundingSize(mesh.positions);
    const longest = Math.max(...size);
    if (longest === 0) return { mesh, size };
    const factor = side / longest;
    const positions = mesh.positions.map((x) => x * factor);
    return { mesh: { positions, triangles: mesh.triangles }, size: [size[0] * factor, size[1] * factor, size[2] * factor] };
}

/** The surface of a sampled field as a binary STL whose longest side is `side` millimetres, and the print's size. */
export function printStl(grid: FieldGrid, side: number): { stl: ArrayBuffer; size: Size } {
    const { mesh, size } = scaledToSide(marchingCubes(grid), side);
    return { stl: binaryStl(mesh), size };
}

/** A print's size in words, to a tenth of a millimetre: "50 × 25 × 25 mm". */
export function sizeWords(size: Size): string {
    return `${size.map((x) => String(Number(x.toFixed(1)))).join(' × ')} mm`;
}
