// The Felzenszwalb–Huttenlocher distance transform against brute force, and the signed field built
// from it: negative inside, and within the half-pixel it promises of the exact outline.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { type Mask, signedDistanceTransform, squaredDistanceTransform } from '../../lib/glyph/distance-transform.ts';
import { maskFromField, ringGlyphField } from '../../lib/glyph/ring-glyph.ts';
import { seededRandom } from '../helpers/random.ts';

function bruteForceSquared(width: number, height: number, marked: (i: number) => boolean): number[] {
    const out: number[] = [];
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            let best = Infinity;
            for (let j = 0; j < height; j++) for (let i = 0; i < width; i++) if (marked(j * width + i)) best = Math.min(best, (x - i) ** 2 + (y - j) ** 2);
            out.push(best);
        }
    }
    return out;
}

function randomMask(random: () => number, width: number, height: number, density: number): Mask {
    return { width, height, data: Uint8Array.from({ length: width * height }, () => (random() < density ? 1 : 0)) };
}

describe('the Euclidean distance transform', () => {
    test('equals brute force exactly on random masks of many shapes and densities', () => {
        const random = seededRandom(5);
        for (let trial = 0; trial < 40; trial++) {
            const width = 1 + Math.floor(random() * 23), height = 1 + Math.floor(random() * 19);
            const mask = randomMask(random, width, height, [0.01, 0.05, 0.3, 0.9][trial % 4]);
            if (!mask.data.includes(1)) mask.data[Math.floor(random() * mask.data.length)] = 1;
            const marked = (i: number) => mask.data[i] === 1;
            assert.deepEqual([...squaredDistanceTransform(width, height, marked)], bruteForceSquared(width, height, marked), `trial ${trial}: ${width} × ${height}`);
        }
    });

    test('a single marked pixel gives the squared distance to it everywhere', () => {
        const field = squaredDistanceTransform(9, 7, (i) => i === 3 * 9 + 2);
        assert.equal(field[0], 2 * 2 + 3 * 3);
        assert.equal(field[6 * 9 + 8], 6 * 6 + 3 * 3);
    });

    test('the signed field is negative inside, positive outside, ±0.5 on the pixels either side of the boundary', () => {
        const random = seededRandom(11);
        const mask = randomMask(random, 32, 32, 0.4);
        const signed = signedDistanceTransform(mask);
        for (let i = 0; i < signed.length; i++) assert.equal(signed[i] < 0, mask.data[i] === 1, `pixel ${i}`);
        const toOther = bruteForceSquared(32, 32, (i) => mask.data[i] === 0);
        for (let i = 0; i < signed.length; i++) if (mask.data[i] === 1) assert.equal(signed[i], -(Math.sqrt(toOther[i]) - 0.5));
        const edgePixels = [...signed].filter((d) => Math.abs(d) === 0.5).length;
        assert.ok(edgePixels > 100, `${edgePixels} pixels beside the boundary`);
    });

    test('on a shape with an exact field, the transform is within a pixel of the truth', () => {
        const resolution = 256;
        const signed = signedDistanceTransform(maskFromField(ringGlyphField, resolution));
        let worst = 0;
        for (let j = 0; j < resolution; j++) {
            for (let i = 0; i < resolution; i++) {
                const truth = ringGlyphField([(i + 0.5) / resolution, (j + 0.5) / resolution]) * resolution;
                // Only outside is the min of two exact fields exact; inside it is a bound near the crossing.
                if (truth > 0) worst = Math.max(worst, Math.abs(signed[j * resolution + i] - truth));
            }
        }
        assert.ok(worst < 1, `worst error ${worst} pixels`);
    });
});
