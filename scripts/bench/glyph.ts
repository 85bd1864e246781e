// The glyph bench: how far the live glyph's reconstructed outline lies from the true one, for each
// texture size and magnification, bitmap against distance, on the float64 twin in Node (no browser).
// The glyph is the built-in ring (lib/glyph/ring-glyph.ts), whose exact field is the reference.
import { performance } from 'node:perf_hooks';
import { GLYPH_SPREAD, type GlyphSource, type GlyphTexture, buildGlyphTexture, glyphDistance, glyphSource, sampleGlyph } from '../../lib/glyph/glyph-texture.ts';
import { maskFromField, ringGlyphField } from '../../lib/glyph/ring-glyph.ts';
import { LIVE_GLYPH } from '../../lib/scenes/live-glyph.ts';

const SIZES = [16, 32, 64, 128];
const MAGNIFICATIONS = [4, 8, 16];
/** The page's mask resolution, and a finer one to show what the mask itself costs in accuracy. */
const MASK_RESOLUTIONS = [LIVE_GLYPH.maskResolution, 2048];

export type EdgeError = { mean: number; max: number };
export type GlyphRow = { maskResolution: number; size: number; buildMs: number; magnification: number; bitmap: EdgeError; distance: EdgeError };

/** The outline's length, by the coarea formula on a fine grid: the area where |f| < δ over 2δ (the field's slope is 1). */
function perimeter(resolution = 4096, band = 2 / 4096): number {
    let inBand = 0;
    for (let j = 0; j < resolution; j++) {
        for (let i = 0; i < resolution; i++) if (Math.abs(ringGlyphField([(i + 0.5) / resolution, (j + 0.5) / resolution])) < band) inBand++;
    }
    return inBand / resolution ** 2 / (2 * band);
}

/**
 * Samples the texture at every pixel centre of an (N·M)² screen over the whole texture and compares
 * inside/outside with the exact field. Mean error: the misclassified area over the outline's length
 * (the mean distance between the two outlines); max: the farthest misclassified pixel from the true
 * outline. Both in screen pixels.
 */
function edgeErrors(texture: GlyphTexture, magnification: number, length: number): { bitmap: EdgeError; distance: EdgeError } {
    const pixels = texture.size * magnification;
    const tally = { bitmap: { wrong: 0, max: 0 }, distance: { wrong: 0, max: 0 } };
    for (let j = 0; j < pixels; j++) {
        for (let i = 0; i < pixels; i++) {
            const uv: [number, number] = [(i + 0.5) / pixels, (j + 0.5) / pixels];
            const truth = ringGlyphField(uv);
            const [encoded, coverage] = sampleGlyph(texture, uv);
            for (const [name, inside] of [['bitmap', coverage > 0.5], ['distance', glyphDistance(encoded) < 0]] as const) {
                if (inside === truth < 0) continue;
                tally[name].wrong++;
                tally[name].max = Math.max(tally[name].max, Math.abs(truth));
            }
        }
    }
    const toPixels = (x: number) => x * pixels;
    const result = (t: { wrong: number; max: number }): EdgeError => ({ mean: toPixels(t.wrong / pixels ** 2 / length), max: toPixels(t.max) });
    return { bitmap: result(tally.bitmap), distance: result(tally.distance) };
}

export function measureGlyphs(): { rows: GlyphRow[]; transformMs: Record<number, number> } {
    const length = perimeter();
    const rows: GlyphRow[] = [];
    const transformMs: Record<number, number> = {};
    for (const maskResolution of MASK_RESOLUTIONS) {
        const mask = maskFromField(ringGlyphField, maskResolution);
        let start = performance.now();
        const source: GlyphSource = glyphSource(mask);
        transformMs[maskResolution] = performance.now() - start;
        for (const size of SIZES) {
            start = performance.now();
            const texture = buildGlyphTexture(source, size);
            const buildMs = performance.now() - start;
            for (const magnification of MAGNIFICATIONS) rows.push({ maskResolution, size, buildMs, magnification, ...edgeErrors(texture, magnification, length) });
        }
    }
    return { rows, transformMs };
}

const fixed = (x: number, digits = 2) => x.toFixed(digits);

/** The markdown section for the bench report. */
export function glyphSection({ rows, transformMs }: ReturnType<typeof measureGlyphs>): string {
    const lines = [
        '## Glyph textures: size against edge error',
        '',
        'The live glyph of Level 5 keeps one letter in two textures of the same size: the bitmap (coverage, 8 bits a texel) and the',
        'signed distance (8 bits a texel, ±0.125 texture widths). Both are read with bilinear filtering; the bitmap\'s outline is where',
        'the filtered coverage crosses 0.5, the distance\'s where the filtered distance crosses 0. The glyph is the built-in ring',
        '(`lib/glyph/ring-glyph.ts`), whose exact field is the reference: every pixel centre of an (N·M)² screen over the texture is',
        'classified both ways and compared with the true sign. *Mean* is the misclassified area divided by the outline\'s length (the mean',
        'gap between the two outlines), *max* the farthest misclassified pixel from the true outline, both in screen pixels at',
        'magnification M (texels × M). A GPU pays the same for both channels (four texel reads), so the run time that differs is the',
        'texture\'s build on the CPU, measured here in Node (wall-clock, on a shared machine).',
        `One distance byte steps by ${fixed((2 * GLYPH_SPREAD) / 255, 5)} texture widths: ${fixed((2 * GLYPH_SPREAD * 128) / 255, 2)} of a texel at 128², so the largest`,
        'texture is limited by its 8 bits as much as by its size, and a finer mask does not help it.',
        '',
        `Distance transform of the mask (Felzenszwalb–Huttenlocher, both signs): ${Object.entries(transformMs).map(([r, ms]) => `${fixed(ms, 0)} ms at ${r} × ${r}`).join(', ')}.`,
        '',
        '| mask | texture | bytes a channel | build (ms) | M | bitmap mean (px) | bitmap max (px) | distance mean (px) | distance max (px) |',
        '| --- | --- | --- | --- | --- | --- | --- | --- | --- |',
        ...rows.map((r) => `| ${r.maskResolution}² | ${r.size}² | ${r.size * r.size} | ${fixed(r.buildMs, 1)} | ${r.magnification}× | ` +
            `${fixed(r.bitmap.mean)} | ${fixed(r.bitmap.max)} | ${fixed(r.distance.mean)} | ${fixed(r.distance.max)} |`),
        '',
    ];
    return lines.join('\n');
}
