// The picture a widget shows when the browser has no WebGL2: painted on a 2D canvas pixel by pixel
// from the float64 twin's colour function, at half the CSS size (a coarse still is enough).
import type { Rgb } from '../../lib/color.ts';
import type { Vec2 } from '../../lib/vec.ts';
import { element } from '../parts/figure.ts';

/** `colorAt` receives GL-style pixel centres (y up), as the scene shaders' gl_FragCoord. */
export function paintPixels(context: CanvasRenderingContext2D, width: number, height: number, colorAt: (fragCoord: Vec2) => Rgb): void {
    const image = context.createImageData(width, height);
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const [r, g, b] = colorAt([x + 0.5, height - y - 0.5]);
            const i = (y * width + x) * 4;
            image.data[i] = 255 * Math.min(1, Math.max(0, r));
            image.data[i + 1] = 255 * Math.min(1, Math.max(0, g));
            image.data[i + 2] = 255 * Math.min(1, Math.max(0, b));
            image.data[i + 3] = 255;
        }
    }
    context.putImageData(image, 0, 0);
}

/**
 * Paints `colorAt(fragCoord, resolution)` over width × height; past `maxPixels` (a costly twin) it
 * paints a smaller picture of about that many pixels and scales it up.
 */
export function paintStill(context: CanvasRenderingContext2D, width: number, height: number, colorAt: (fragCoord: Vec2, resolution: Vec2) => Rgb, maxPixels = Infinity): void {
    if (width * height <= maxPixels) {
        paintPixels(context, width, height, (fragCoord) => colorAt(fragCoord, [width, height]));
        return;
    }
    const scale = Math.sqrt(maxPixels / (width * height));
    const small = element('canvas');
    small.width = Math.max(1, Math.round(width * scale));
    small.height = Math.max(1, Math.round(height * scale));
    const smallContext = small.getContext('2d');
    if (!smallContext) return;
    paintPixels(smallContext, small.width, small.height, (fragCoord) => colorAt(fragCoord, [small.width, small.height]));
    context.imageSmoothingQuality = 'high';
    context.drawImage(small, 0, 0, width, height);
}

/** Sizes the 2D canvas to half its CSS size and hands it to `paint`. */
export function paintHalfSize(context: CanvasRenderingContext2D, paint: (context: CanvasRenderingContext2D, width: number, height: number) => void): void {
    const { canvas } = context;
    canvas.width = Math.max(1, Math.round(canvas.clientWidth / 2));
    canvas.height = Math.max(1, Math.round(canvas.clientHeight / 2));
    paint(context, canvas.width, canvas.height);
}
