// The exact Euclidean distance transform of a bitmap (Felzenszwalb & Huttenlocher 2012): the
// squared distance from every pixel centre to the nearest marked pixel centre, in linear time, as
// one 1D lower envelope of parabolas per row and then per column (Level 5's live glyph).

/** A bitmap of width × height pixels, row by row from the bottom (y up, as textures are): 1 marks inside. */
export type Mask = { width: number; height: number; data: Uint8Array };

/** Far enough to stand for "no marked pixel at all" yet finite, so sums of it stay finite. */
const FAR = 1e20;

/**
 * The 1D squared distance transform of f: out[q] = min over p of (q − p)² + f[p], read from `f` at
 * start, start + stride, … (n values) and written to `out` at the same places.
 */
function transform1d(f: Float64Array, out: Float64Array, start: number, stride: number, n: number, v: Int32Array, z: Float64Array): void {
    // v holds the apexes of the lower envelope's parabolas, z the boundaries between them.
    let k = 0;
    v[0] = 0;
    z[0] = -Infinity;
    z[1] = Infinity;
    const at = (i: number) => f[start + i * stride];
    for (let q = 1; q < n; q++) {
        let s = (at(q) + q * q - (at(v[k]) + v[k] * v[k])) / (2 * q - 2 * v[k]);
        while (s <= z[k]) {
            k--;
            s = (at(q) + q * q - (at(v[k]) + v[k] * v[k])) / (2 * q - 2 * v[k]);
        }
        k++;
        v[k] = q;
        z[k] = s;
        z[k + 1] = Infinity;
    }
    k = 0;
    for (let q = 0; q < n; q++) {
        while (z[k + 1] < q) k++;
        out[start + q * stride] = (q - v[k]) * (q - v[k]) + at(v[k]);
    }
}

/** Squared distance, in pixels, from each pixel centre to the nearest pixel where `marked` holds. */
export function squaredDistanceTransform(width: number, height: number, marked: (index: number) => boolean): Float64Array {
    const grid = new Float64Array(width * height);
    for (let i = 0; i < grid.length; i++) grid[i] = marked(i) ? 0 : FAR;
    const rows = new Float64Array(width * height);
    const longest = Math.max(width, height);
    const v = new Int32Array(longest);
    const z = new Float64Array(longest + 1);
    for (let y = 0; y < height; y++) transform1d(grid, rows, y * width, 1, width, v, z);
    for (let x = 0; x < width; x++) transform1d(rows, grid, x, width, height, v, z);
    return grid;
}

/**
 * Signed distance, in pixels, from each pixel centre to the mask's boundary, negative inside. The
 * boundary runs between an inside and an outside pixel, half a pixel from each centre, so the
 * distance to the nearest pixel of the other kind is shortened by 0.5.
 */
export function signedDistanceTransform(mask: Mask): Float64Array {
    const { width, height, data } = mask;
    const toInside = squaredDistanceTransform(width, height, (i) => data[i] !== 0);
    const toOutside = squaredDistanceTransform(width, height, (i) => data[i] === 0);
    const signed = new Float64Array(width * height);
    for (let i = 0; i < signed.length; i++) {
        signed[i] = data[i] !== 0 ? -(Math.sqrt(toOutside[i]) - 0.5) : Math.sqrt(toInside[i]) - 0.5;
    }
    return signed;
}
