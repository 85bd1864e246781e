// The widget pass's code, run inside a site page (each function is passed to page.evaluate, so each
// is self-contained), that notes what a bare frame replays: the program object each figure's last
// frame drew with, in its own context, and the widget's second pictures with programs of their own.
import type { BenchWindow, Prepared } from './in-page.ts';

/**
 * Notes what a bare frame replays of the figure's next frame: the program object it draws with, in its own
 * context and on its canvas, keeping the uniform values that frame set, the textures it leaves on the samplers'
 * units and its buffer size. A program compiled again from the same source read up to 15 % apart from its widget,
 * in either direction, from run to run; the very program object leaves only the widget's own work between the two.
 * linked: one more bare program, a linked figure's, drawn in the same bare frame.
 */
export async function prepareFigure(node: HTMLElement, linked: boolean): Promise<Prepared> {
    const w = window as BenchWindow;
    const widget = window.signedDistance.widgets.get(node)!;
    const canvas = node.querySelector('canvas')!;
    const gl = canvas.getContext('webgl2')!; // the widget's context: a canvas answers with the one it has
    widget.invalidate(); // a frame as any other, at the scale the timed frames are drawn at
    for (let i = 0; i < 2; i++) await new Promise((resolve) => requestAnimationFrame(resolve));
    const program = gl.getParameter(gl.CURRENT_PROGRAM) as WebGLProgram;
    const samplers: number[] = [gl.SAMPLER_2D, gl.INT_SAMPLER_2D, gl.UNSIGNED_INT_SAMPLER_2D];
    const activeTexture = gl.getParameter(gl.ACTIVE_TEXTURE) as number;
    const textures: [number, WebGLTexture | null][] = [];
    for (let i = 0; i < (gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number); i++) {
        const info = gl.getActiveUniform(program, i)!;
        if (!samplers.includes(info.type)) continue;
        const unit = gl.getUniform(program, gl.getUniformLocation(program, info.name)!) as number;
        gl.activeTexture(gl.TEXTURE0 + unit);
        textures.push([unit, gl.getParameter(gl.TEXTURE_BINDING_2D) as WebGLTexture | null]);
    }
    gl.activeTexture(activeTexture);
    if (!linked) w.benchBare = [];
    w.benchBare!.push({ gl, program, textures, activeTexture, width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, pixel: new Uint8Array(4) });
    return { name: node.dataset.widget ?? '', width: gl.drawingBufferWidth, height: gl.drawingBufferHeight };
}

/**
 * Finds the widget's second pictures: a part with a canvas of its own beside the picture, drawn by a WebGL2
 * program of its own and able to repaint what it last painted (widgets/parts/outside-view.ts). Every bare frame
 * repaints them with their last shapes (the draw calls, not the JavaScript that made the shapes) and every frame
 * reads each back. Returns their canvases' class names.
 */
export function installSecondPictures(figure: HTMLElement): string[] {
    const picture = figure.querySelector('canvas');
    const widget = window.signedDistance.widgets.get(figure) as unknown as Record<string, unknown>;
    const parts = Object.values(widget).filter((part): part is { canvas: HTMLCanvasElement; repaint: () => void } => {
        const candidate = part as { canvas?: unknown; repaint?: unknown } | null;
        return typeof candidate === 'object' && candidate !== null && candidate.canvas instanceof HTMLCanvasElement && candidate.canvas !== picture && typeof candidate.repaint === 'function';
    });
    // A canvas that already has a WebGL2 context answers with it; one with a 2D context answers null.
    const drawn = parts.flatMap((part) => {
        const gl = part.canvas.getContext('webgl2');
        return gl ? [{ gl, repaint: () => part.repaint(), pixel: new Uint8Array(4), name: part.canvas.className }] : [];
    });
    (window as BenchWindow).benchSecondPictures = drawn;
    return drawn.map(({ name }) => name);
}
