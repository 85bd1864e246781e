// A glyph as one small two-channel byte texture (Level 5's live glyph): red holds the signed
// distance to the outline, green the bitmap (how much of the texel the letter covers). Built from a
// high-resolution mask, read back as shaders/glyph/sampleGlyph.glsl and glyphDistance.glsl read it.
import { type Mask, signedDistanceTransform } from './distance-transform.ts';

/** N × N texels, two bytes each (distance, coverage), rows from the bottom. */
export type GlyphTexture = { size: number; data: Uint8Array };

/** The distance a byte can hold, in texture widths each side of the outline: farther is clamped. */
export const GLYPH_SPREAD = 0.125;

/** Valve's encoding: 0.5 on the outline, above it inside, 1/255 steps over ±GLYPH_SPREAD. */
export function encodeDistance(d: number): number {
    return Math.round(255 * Math.min(1, Math.max(0, 0.5 - d / (2 * GLYPH_SPREAD))));
}

/** shaders/glyph/glyphDistance.glsl — a filtered distance byte (0–1) back to texture widths. */
export function glyphDistance(encoded: number): number {
    return (0.5 - encoded) * 2 * GLYPH_SPREAD;
}

/** The mask's signed distance field, in its own pixels: computed once, sampled for every texture size. */
export type GlyphSource = { mask: Mask; signed: Float64Array };

export function glyphSource(mask: Mask): GlyphSource {
    if (mask.width !== mask.height) throw new Error(`a glyph mask is square, not ${mask.width} × ${mask.height}`);
    return { mask, signed: signedDistanceTransform(mask) };
}

/**
 * A grid of n × n values read at (x, y) in index units (value centres at integers): the four nearest
 * mixed by their distances, as a texture unit's linear filter does, indices clamped at the edges.
 */
function bilinear(n: number, x: number, y: number, value: (i: number, j: number) => number): number {
    const x0 = Math.floor(x), y0 = Math.floor(y);
    const fx = x - x0, fy = y - y0;
    const clampIndex = (k: number) => Math.min(n - 1, Math.max(0, k));
    const at = (i: number, j: number) => value(clampIndex(i), clampIndex(j));
    const bottom = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * fx;
    const top = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * fx;
    return bottom + (top - bottom) * fy;
}

/** The N × N texture: the distance at each texel centre, and the share of the texel's mask pixels inside. */
export function buildGlyphTexture(source: GlyphSource, size: number): GlyphTexture {
    const resolution = source.mask.width;
    const block = resolution / size;
    if (!Number.isInteger(block) || block < 1) throw new Error(`a ${resolution}-pixel mask does not divide into ${size} texels`);
    const data = new Uint8Array(size * size * 2);
    for (let j = 0; j < size; j++) {
        for (let i = 0; i < size; i++) {
            const centre = (k: number) => (k + 0.5) * block - 0.5;
            const d = bilinear(resolution, centre(i), centre(j), (x, y) => source.signed[y * resolution + x]) / resolution;
            let covered = 0;
            for (let y = j * block; y < (j + 1) * block; y++) {
                for (let x = i * block; x < (i + 1) * block; x++) covered += source.mask.data[y * resolution + x] !== 0 ? 1 : 0;
            }
            data[(j * size + i) * 2] = encodeDistance(d);
            data[(j * size + i) * 2 + 1] = Math.round((255 * covered) / (block * block));
        }
    }
    return { size, data };
}

/**
 * shaders/glyph/sampleGlyph.glsl — both channels at uv (0–1 across the texture), each filtered from
 * its four nearest texels as a texture unit's linear filter does, edges clamped. Returns 0–1 values.
 */
export function sampleGlyph(texture: GlyphTexture, uv: readonly [number, number]): [number, number] {
    const n = texture.size;
    const channel = (c: number) => bilinear(n, uv[0] * n - 0.5, uv[1] * n - 0.5, (x, y) => texture.data[(y * n + x) * 2 + c] / 255);
    return [channel(0), channel(1)];
}
