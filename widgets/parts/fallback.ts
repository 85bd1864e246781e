// Paints a still picture on a 2D canvas pixel by pixel from a float64 colour function: what a
// widget shows when the browser has no WebGL2.
import type { Rgb } from '../../lib/color.ts';

/** `colorAt` receives GL-style pixel centres (y up), as the scene shaders' gl_FragCoord. */
export function paintPixels(context: CanvasRenderingContext2D, width: number, height: number, colorAt: (fragCoord: [number, number]) => Rgb): void {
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
