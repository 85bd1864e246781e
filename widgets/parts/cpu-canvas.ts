// The 2D context of an overlay redrawn while the reader drags: rastered on the CPU. Chromium
// otherwise rasters a 2D canvas through the GPU, and on a software GL (llvmpipe) the look-at
// camera's outside view, some 1,400 translucent arcs, took about 200 ms a frame there and 2 ms here.
export function cpuContext(canvas: HTMLCanvasElement): CanvasRenderingContext2D | null {
    return canvas.getContext('2d', { willReadFrequently: true });
}
