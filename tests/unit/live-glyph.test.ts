// The live glyph's twin in Node: the texture's two channels say what they promise, the distance
// channel keeps the outline where the ring's exact field has it, and the pointer, the view and the
// zoom agree with the shader's pixel mapping.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { GLYPH_SPREAD, buildGlyphTexture, encodeDistance, glyphDistance, glyphSource, sampleGlyph } from '../../lib/glyph/glyph-texture.ts';
import { maskFromField, ringGlyphField } from '../../lib/glyph/ring-glyph.ts';
import { type GlyphView, glyphPixel, pointerToGlyph, zoomAbout } from '../../lib/scenes/live-glyph.ts';

const ring = glyphSource(maskFromField(ringGlyphField, 512));

describe('the glyph texture', () => {
    test('a distance byte decodes to within half a step of what was encoded, and clamps past the spread', () => {
        for (const d of [-0.2, -0.125, -0.03, 0, 0.011, 0.1249, 0.3]) {
            const back = glyphDistance(encodeDistance(d) / 255);
            const clamped = Math.min(GLYPH_SPREAD, Math.max(-GLYPH_SPREAD, d));
            assert.ok(Math.abs(back - clamped) <= GLYPH_SPREAD / 255 + 1e-12, `${d} → ${back}`);
        }
        assert.ok(encodeDistance(-0.01) > 127 && encodeDistance(0.01) < 128, 'inside encodes above the middle');
    });

    test('at each texel centre the distance channel is within a mask pixel of the exact field, and the bitmap is the covered share', () => {
        for (const size of [16, 64]) {
            const texture = buildGlyphTexture(ring, size);
            let worst = 0;
            for (let j = 0; j < size; j++) {
                for (let i = 0; i < size; i++) {
                    const uv: [number, number] = [(i + 0.5) / size, (j + 0.5) / size];
                    const truth = ringGlyphField(uv);
                    const [encoded, coverage] = sampleGlyph(texture, uv);
                    if (truth > 0 && truth < GLYPH_SPREAD * 0.9) worst = Math.max(worst, Math.abs(glyphDistance(encoded) - truth));
                    if (Math.abs(truth) > 1 / size) assert.equal(coverage, truth < 0 ? 1 : 0, `texel ${i}, ${j} of ${size}: coverage ${coverage}, field ${truth}`);
                }
            }
            assert.ok(worst < 1 / 512 + GLYPH_SPREAD / 255, `${size}²: worst distance error ${worst}`);
        }
    });

    test('a bilinear read at a texel centre returns that texel; between two it returns their mean', () => {
        const texture = { size: 2, data: Uint8Array.from([0, 10, 255, 20, 51, 30, 102, 40]) };
        assert.deepEqual(sampleGlyph(texture, [0.25, 0.25]), [0, 10 / 255]);
        assert.deepEqual(sampleGlyph(texture, [0.75, 0.75]), [102 / 255, 40 / 255]);
        const middle = sampleGlyph(texture, [0.5, 0.25]);
        assert.ok(Math.abs(middle[0] - 127.5 / 255) < 1e-15 && Math.abs(middle[1] - 15 / 255) < 1e-15, String(middle));
        assert.deepEqual(sampleGlyph(texture, [-3, 0.25]), [0, 10 / 255], 'edges clamp');
    });

    test('a 16² distance texture keeps the outline better than a 16² bitmap', () => {
        const texture = buildGlyphTexture(ring, 16);
        const wrong = { bitmap: 0, distance: 0 };
        for (let j = 0; j < 256; j++) {
            for (let i = 0; i < 256; i++) {
                const uv: [number, number] = [(i + 0.5) / 256, (j + 0.5) / 256];
                const inside = ringGlyphField(uv) < 0;
                const [encoded, coverage] = sampleGlyph(texture, uv);
                if (coverage > 0.5 !== inside) wrong.bitmap++;
                if (glyphDistance(encoded) < 0 !== inside) wrong.distance++;
            }
        }
        assert.ok(wrong.distance < 0.8 * wrong.bitmap, JSON.stringify(wrong));
    });
});

describe('the live glyph view', () => {
    const view: GlyphView = { center: [0.4, 0.6], zoom: 3 };

    test('a pointer over a pixel centre maps to the texture point that pixel shows, in either panel', () => {
        const size: [number, number] = [300, 150];
        for (const [x, y] of [[10, 20], [149, 75], [151, 3], [299, 149]]) {
            const shown = glyphPixel([x + 0.5, size[1] - y - 0.5], size, view).uv;
            const pointed = pointerToGlyph([x + 0.5, y + 0.5], size, view);
            assert.ok(Math.hypot(shown[0] - pointed[0], shown[1] - pointed[1]) < 1e-12, `(${x}, ${y}): ${shown} vs ${pointed}`);
        }
    });

    test('zooming about a point keeps that point where it was on screen', () => {
        const size: [number, number] = [300, 150];
        const anchor = pointerToGlyph([220, 40], size, view);
        const zoomed = zoomAbout(view, anchor, 7.5);
        assert.equal(zoomed.zoom, 7.5);
        const after = pointerToGlyph([220, 40], size, zoomed);
        assert.ok(Math.hypot(after[0] - anchor[0], after[1] - anchor[1]) < 1e-12);
    });
});
