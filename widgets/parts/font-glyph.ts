// A letter drawn with the reader's own serif font on a 2D canvas and thresholded to a mask, the
// input of the live glyph's textures (Level 5). No font is fetched: the browser's system font draws it.
import type { Mask } from '../../lib/glyph/distance-transform.ts';

/** Share of the mask's height the letter's ink box fills; the rest leaves room for glow and shadow. */
const INK_SHARE = 0.62;

export function rasterizeLetter(letter: string, resolution: number): Mask {
    const canvas = new OffscreenCanvas(resolution, resolution);
    const context = canvas.getContext('2d', { willReadFrequently: true });
    if (!context) throw new Error('no 2D canvas to draw the letter on');
    const font = (px: number) => `bold ${px}px Georgia, "DejaVu Serif", serif`;
    context.font = font(100);
    const probe = context.measureText(letter);
    const inkWidth = probe.actualBoundingBoxLeft + probe.actualBoundingBoxRight;
    const inkHeight = probe.actualBoundingBoxAscent + probe.actualBoundingBoxDescent;
    const scale = (INK_SHARE * resolution) / Math.max(inkWidth, inkHeight, 1);
    context.font = font(100 * scale);
    context.fillStyle = '#fff';
    // Centre the ink box, not the advance box: letters with descenders sit as high as the rest.
    const left = 0.5 * resolution - 0.5 * inkWidth * scale + probe.actualBoundingBoxLeft * scale;
    const baseline = 0.5 * resolution + 0.5 * inkHeight * scale - probe.actualBoundingBoxDescent * scale;
    context.fillText(letter, left, baseline);
    const pixels = context.getImageData(0, 0, resolution, resolution).data;
    const data = new Uint8Array(resolution * resolution);
    for (let y = 0; y < resolution; y++) {
        // Canvas rows run top-down; the mask's, like a texture's, bottom-up.
        for (let x = 0; x < resolution; x++) data[(resolution - 1 - y) * resolution + x] = pixels[(y * resolution + x) * 4 + 3] >= 128 ? 1 : 0;
    }
    return { width: resolution, height: resolution, data };
}
