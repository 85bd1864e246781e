// Counts made on the GPU and read back (Level 5): a scene writes per-pixel evaluation counts into
// a float target, and the widget averages each channel over the picture.
import type { PixelReadback } from '../base/offscreen.ts';

/** The mean of each of the four channels over every pixel of a float readback. */
export function channelMeans(readback: PixelReadback): [number, number, number, number] {
    const sums = [0, 0, 0, 0];
    for (let i = 0; i < readback.data.length; i++) sums[i % 4] += readback.data[i];
    const pixels = readback.width * readback.height;
    return sums.map((s) => s / pixels) as [number, number, number, number];
}

/** The share of pixels whose channel holds exactly this value (a status code, say). */
export function shareOf(readback: PixelReadback, channel: number, value: number): number {
    let count = 0;
    for (let i = channel; i < readback.data.length; i += 4) if (readback.data[i] === value) count++;
    return count / (readback.width * readback.height);
}
