// The marching-cubes tables, derived rather than typed in: for each of the 256 ways a cube's
// corners can fall inside or outside, the triangles of the surface through it as triples of
// edge numbers. Each face is cut so that its inside corners are kept apart (an ambiguous face
// separates its two inside corners), a rule that depends on the face alone, so two cubes sharing
// a face cut it the same way and the mesh has no cracks.

/** Corner c sits at (c & 1, c >> 1 & 1, c >> 2 & 1) of the unit cube. */
export const CORNERS: readonly (readonly [number, number, number])[] = Array.from({ length: 8 }, (_, c) => [c & 1, (c >> 1) & 1, (c >> 2) & 1] as const);

/** Edge e runs along axis e >> 2 from corner EDGES[e][0] (its low end) to EDGES[e][1]. */
export const EDGES: readonly (readonly [number, number])[] = [0, 1, 2].flatMap((axis) =>
    [0, 1, 2, 3, 4, 5, 6, 7].filter((c) => !(c & (1 << axis))).map((c) => [c, c | (1 << axis)] as const),
);

function edgeBetween(a: number, b: number): number {
    return EDGES.findIndex(([p, q]) => (p === a && q === b) || (p === b && q === a));
}

/** Each face's corners counter-clockwise as seen from outside the cube. */
const FACES: number[][] = [0, 1, 2].flatMap((axis) => {
    const u = 1 << ((axis + 1) % 3);
    const v = 1 << ((axis + 2) % 3);
    return [0, 1].map((side) => {
        const base = side << axis;
        // (0,0) → (1,0) → (1,1) → (0,1) in (u, v) turns counter-clockwise about +axis.
        const ring = [base, base | u, base | u | v, base | v];
        return side === 1 ? ring : ring.reverse();
    });
});

/** The triangles of one case (bit c set: corner c is inside), outward-facing toward the outside corners. */
function caseTriangles(inside: number): number[] {
    const isIn = (c: number) => ((inside >> c) & 1) === 1;
    // next[e]: the edge the surface's boundary goes to from edge e, walking with the inside on the left.
    const next = new Map<number, number>();
    for (const face of FACES) {
        for (let k = 0; k < 4; k++) {
            const before = face[(k + 3) % 4];
            if (!isIn(face[k]) || isIn(before)) continue;
            // An inside run starts at face[k]; follow it to its last inside corner.
            let last = k;
            while (isIn(face[(last + 1) % 4]) && (last + 1) % 4 !== k) last = (last + 1) % 4;
            const entry = edgeBetween(before, face[k]);
            const exit = edgeBetween(face[last], face[(last + 1) % 4]);
            next.set(exit, entry);
        }
    }
    const triangles: number[] = [];
    const seen = new Set<number>();
    for (const start of next.keys()) {
        if (seen.has(start)) continue;
        const loop: number[] = [];
        for (let e = start; !seen.has(e); e = next.get(e)!) {
            seen.add(e);
            loop.push(e);
        }
        triangles.push(...fan(loop));
    }
    return triangles;
}

function shareAFace(e: number, f: number): boolean {
    const corners = [...EDGES[e], ...EDGES[f]];
    return [0, 1, 2].some((axis) => corners.every((c) => (c >> axis & 1) === (corners[0] >> axis & 1)));
}

// The loop turns counter-clockwise around the inside corners, so it is fanned the other way round.
// A fan's diagonal must not join two points on one face: the cube beside it could join them too,
// and the edge would have four triangles. Some corner of every loop of the 256 cases has such a fan.
function fan(loop: number[]): number[] {
    const k = loop.length;
    for (let first = 0; first < k; first++) {
        const v = (i: number) => loop[(first + i) % k];
        if (Array.from({ length: Math.max(k - 3, 0) }, (_, i) => v(i + 2)).some((e) => shareAFace(v(0), e))) continue;
        return Array.from({ length: k - 2 }, (_, i) => [v(0), v(i + 2), v(i + 1)]).flat();
    }
    throw new Error(`no fan of the loop ${loop.join(' ')} keeps its diagonals off the faces`);
}

/** CASES[inside]: the surface through a cube whose inside corners are the bits of `inside`, three edge numbers per triangle. */
export const CASES: readonly (readonly number[])[] = Array.from({ length: 256 }, (_, inside) => caseTriangles(inside));
