// A still picture from a costly twin (Level 5): paint about `pixels` pixels on a small canvas and
// scale them up to the figure, so a page without WebGL2 waits a moment, not many seconds.
import type { Rgb } from '../../lib/color.ts';
import { paintPixels } from './fallback.ts';
import { element } from './figure.ts';

export function paintCoarse(context: CanvasRenderingContext2D, width: number, height: number, pixels: number, colorAt: (fragCoord: [number, number], resolution: [number, number]) => Rgb): void {
    const scale = Math.min(1, Math.sqrt(pixels / (width * height)));
    const small = element('canvas');
    small.width = Math.max(1, Math.round(width * scale));
    small.height = Math.max(1, Math.round(height * scale));
    const smallContext = small.getContext('2d');
    if (!smallContext) return;
    const resolution: [number, number] = [small.width, small.height];
    paintPixels(smallContext, small.width, small.height, (fragCoord) => colorAt(fragCoord, resolution));
    context.imageSmoothingQuality = 'high';
    context.drawImage(small, 0, 0, width, height);
}
