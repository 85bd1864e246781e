// A list of 2D shapes (widgets/parts/shapes.ts) drawn by the GPU into a canvas of its own, through
// its own WebGL2 context in the page's budget: a quad per shape, its coverage from the shape's signed
// distance (shaders/draw/shapes.frag). The quads are six vertices each, not instances: llvmpipe
// draws instances one small batch at a time, and the outside view's 320 moving shapes took it 4.0 ms
// instanced against 2.7 ms so (at 424 × 318, before the backdrop was kept in a texture). The vertices
// carry nothing: each reads its shape from a float texture, three texels a shape, so a new list is
// written and uploaded once per shape rather than once per vertex.
import { composeShader } from '../../lib/glsl/compose.ts';
import type { LinkedShader } from '../../lib/glsl/link.ts';
import { type Program, createProgram, setUniforms } from '../../lib/gl/program.ts';
import { ContextLife } from '../base/context-life.ts';
import { FLOATS_PER_ROW, type Ink, SHAPES_PER_ROW, type ShapeList, TEXELS_PER_SHAPE } from './shapes.ts';
import shapesVertex from '../../shaders/draw/shapes.vert';
import shapesFragment from '../../shaders/draw/shapes.frag';

/** The program's two stages, for a code panel. */
export const SHAPE_SHADERS: readonly LinkedShader[] = [shapesVertex, shapesFragment];

const VERTICES_PER_SHAPE = 6;

type Resources = { program: Program; vertexArray: WebGLVertexArrayObject; shapes: WebGLTexture; backdrop: WebGLFramebuffer; backdropTexture: WebGLTexture };

/** Shapes that stay while the others move (a scene's fixed lines), known by a key that changes when they do; made only then. */
export type Backdrop = { key: string; shapes: () => ShapeList };

export class GLShapes {
    private readonly life: ContextLife;
    private resources: Resources | null = null;
    private rows = 0; // the shapes' texture's height
    private backdropKey: string | null = null;
    private filled: { list: ShapeList; revision: number } | null = null; // what the shapes' texture holds

    /** `redraw` is asked for whenever the context is new, restored or resized; `missing` when there is no WebGL2. */
    constructor(figure: HTMLElement, canvas: HTMLCanvasElement, events: { redraw(): void; missing(): void }) {
        this.life = new ContextLife(figure, () => canvas, {
            setup: () => this.forget(), // built at the next paint, where a failed compile is shown
            lost: () => this.forget(),
            redraw: events.redraw,
            shown: () => {}, // a context given back and taken again is restored, and asks for its redraw then
            missing: events.missing,
        });
    }

    /**
     * Draws the backdrop over the background, then the shapes over it, at the canvas's drawing-buffer
     * size; false while there is no context to draw with. The backdrop is drawn into a texture of its
     * own when its key or the size changes, and copied from there: its long lines cost llvmpipe more
     * than the copy.
     */
    paint(backdrop: Backdrop, shapes: ShapeList, background: Ink): boolean {
        this.life.ensure(); // a still for print may be asked of a figure never scrolled near
        const gl = this.life.live;
        if (!gl) return false;
        const resources = (this.resources ??= this.create(gl));
        const [width, height] = [gl.drawingBufferWidth, gl.drawingBufferHeight];
        const key = `${backdrop.key} ${width} × ${height}`;
        if (key !== this.backdropKey) {
            this.backdropKey = key;
            gl.bindTexture(gl.TEXTURE_2D, resources.backdropTexture);
            gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
            gl.bindFramebuffer(gl.FRAMEBUFFER, resources.backdrop);
            this.draw(gl, resources, backdrop.shapes(), background);
            gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        }
        // The browser clears a canvas's shown buffer lazily, at the next draw or clear into it, and a
        // blit is neither: without this clear the shapes' draw below would wipe the copied backdrop.
        gl.clear(gl.COLOR_BUFFER_BIT);
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, resources.backdrop);
        gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
        this.draw(gl, resources, shapes, null);
        return true;
    }

    /** The drawing buffer's pixels, RGBA rows top-down; read in the task that painted them, before the page shows and clears them. */
    pixels(): Uint8ClampedArray | null {
        const gl = this.life.live;
        if (!gl) return null;
        const [width, height] = [gl.drawingBufferWidth, gl.drawingBufferHeight];
        const bottomUp = new Uint8Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
        const rows = new Uint8ClampedArray(bottomUp.length);
        for (let y = 0; y < height; y++) rows.set(bottomUp.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
        return rows;
    }

    /** Draws the shapes into the bound framebuffer, cleared to `background` first unless it is null. */
    private draw(gl: WebGL2RenderingContext, resources: Resources, shapes: ShapeList, background: Ink | null): void {
        const { program, vertexArray } = resources;
        gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
        if (background) {
            gl.clearColor(background[0] / 255, background[1] / 255, background[2] / 255, 1);
            gl.clear(gl.COLOR_BUFFER_BIT);
        }
        if (shapes.count === 0) return;
        gl.bindTexture(gl.TEXTURE_2D, resources.shapes);
        if (this.filled?.list !== shapes || this.filled.revision !== shapes.revision) this.upload(gl, shapes);
        gl.useProgram(program.id);
        setUniforms(gl, program, { u_resolution: [gl.drawingBufferWidth, gl.drawingBufferHeight] });
        gl.bindVertexArray(vertexArray);
        gl.drawArrays(gl.TRIANGLES, 0, shapes.count * VERTICES_PER_SHAPE);
        gl.bindVertexArray(null);
    }

    private forget(): void {
        this.resources = null;
        this.backdropKey = null;
        this.filled = null;
        this.rows = 0;
    }

    private create(gl: WebGL2RenderingContext): Resources {
        const program = createProgram(gl, composeShader(shapesVertex), composeShader(shapesFragment));
        const vertexArray = gl.createVertexArray(); // with no attributes: the vertices are numbers only
        const shapes = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, shapes);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        gl.enable(gl.BLEND);
        // Non-premultiplied colour over an opaque background, which stays opaque.
        gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
        const backdropTexture = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, backdropTexture);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
        const backdrop = gl.createFramebuffer();
        gl.bindFramebuffer(gl.FRAMEBUFFER, backdrop);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, backdropTexture, 0);
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        return { program, vertexArray, shapes, backdrop, backdropTexture };
    }

    /**
     * Uploads the list's texels to the bound shapes' texture: its full rows, then the part of the last row it
     * fills (a moving outside view fills about half a row). The texture grows to twice the rows needed and is kept.
     */
    private upload(gl: WebGL2RenderingContext, shapes: ShapeList): void {
        this.filled = { list: shapes, revision: shapes.revision };
        if (shapes.rows > this.rows) {
            this.rows = 2 * shapes.rows;
            gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, TEXELS_PER_SHAPE * SHAPES_PER_ROW, this.rows, 0, gl.RGBA, gl.FLOAT, null);
        }
        const fullRows = Math.floor(shapes.count / SHAPES_PER_ROW), inLastRow = shapes.count % SHAPES_PER_ROW;
        if (fullRows > 0) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, TEXELS_PER_SHAPE * SHAPES_PER_ROW, fullRows, gl.RGBA, gl.FLOAT, shapes.data, 0);
        if (inLastRow > 0) gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, fullRows, TEXELS_PER_SHAPE * inLastRow, 1, gl.RGBA, gl.FLOAT, shapes.data, fullRows * FLOATS_PER_ROW);
    }
}
