// The 2D context of an overlay redrawn while the reader drags (the stepper's layer), or of a picture
// drawn without WebGL2: rastered on the CPU. Chromium otherwise rasters a 2D canvas through the GPU,
// and on a software GL (llvmpipe) some 1,400 translucent arcs took about 200 ms a frame there and 2 ms here.
export function cpuContext(canvas: HTMLCanvasElement): CanvasRenderingContext2D | null {
    return canvas.getContext('2d', { willReadFrequently: true });
}
