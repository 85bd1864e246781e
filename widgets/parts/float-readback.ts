// Reads a small float picture back from the GPU: a scene compiled with one more define draws into an
// RGBA32F target of columns × rows pixels, one per item measured (such as a needle), and its values
// come back as numbers, at once (the call waits for the GPU) or soon (a later task, behind a fence).
// The caller's framebuffer, viewport and program are restored afterwards.
import { type Defines, composeShader } from '../../lib/glsl/compose.ts';
import type { LinkedShader } from '../../lib/glsl/link.ts';
import { type Program, type UniformValue, createProgram, setUniforms } from '../../lib/gl/program.ts';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';

/** How often a waiting read's fence is looked at (browsers stretch nested timers to 4 ms), and when it is given up. */
const POLL_MS = 2;
const GIVE_UP_MS = 2000;

export class FloatReadback {
    private readonly programs = new Map<string, Program>();
    private target: { texture: WebGLTexture; framebuffer: WebGLFramebuffer; columns: number; rows: number } | null = null;

    constructor(private readonly gl: WebGL2RenderingContext, private readonly scene: LinkedShader) {}

    /** Whether this GPU can render into a float target at all. */
    get available(): boolean {
        return this.gl.getExtension('EXT_color_buffer_float') !== null;
    }

    /** Draws the scene with `defines` into columns × rows float pixels and returns them, rows bottom-up, RGBA. */
    read(defines: Defines, uniforms: Record<string, UniformValue>, columns: number, rows: number, restore: Program): Float32Array {
        const data = new Float32Array(columns * rows * 4);
        this.drawAndRead(defines, uniforms, columns, rows, restore, () => this.gl.readPixels(0, 0, columns, rows, this.gl.RGBA, this.gl.FLOAT, data));
        return data;
    }

    /**
     * The same pixels without waiting for the GPU: they are copied into a buffer behind a fence, and
     * the promise resolves once the fence has signalled (looked at every POLL_MS), or with null if the
     * context is lost meanwhile or the fence never signals.
     */
    readSoon(defines: Defines, uniforms: Record<string, UniformValue>, columns: number, rows: number, restore: Program): Promise<Float32Array | null> {
        const gl = this.gl;
        const buffer = gl.createBuffer();
        this.drawAndRead(defines, uniforms, columns, rows, restore, () => {
            gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
            gl.bufferData(gl.PIXEL_PACK_BUFFER, columns * rows * 16, gl.STREAM_READ);
            gl.readPixels(0, 0, columns, rows, gl.RGBA, gl.FLOAT, 0);
            gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
        });
        const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
        gl.flush();
        const startedAt = performance.now();
        return new Promise((resolve) => {
            const look = () => {
                // A fence and buffer of a context lost since belong to no context: they are dropped, not asked.
                if (fence === null || gl.isContextLost() || !gl.isSync(fence)) return resolve(null);
                const done = gl.getSyncParameter(fence, gl.SYNC_STATUS) === gl.SIGNALED;
                if (!done && performance.now() - startedAt < GIVE_UP_MS) return void setTimeout(look, POLL_MS);
                let data: Float32Array | null = null;
                if (done) {
                    data = new Float32Array(columns * rows * 4);
                    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
                    gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, data);
                    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
                }
                gl.deleteSync(fence);
                gl.deleteBuffer(buffer);
                resolve(data);
            };
            setTimeout(look, POLL_MS);
        });
    }

    /** Draws into the float target, made at columns × rows (and kept for the next read of that size), and runs `read` with it bound; the caller's state is restored. */
    private drawAndRead(defines: Defines, uniforms: Record<string, UniformValue>, columns: number, rows: number, restore: Program, read: () => void): void {
        const gl = this.gl;
        const framebufferBefore = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
        const viewportBefore = gl.getParameter(gl.VIEWPORT) as Int32Array;
        try {
            gl.bindFramebuffer(gl.FRAMEBUFFER, this.targetOf(columns, rows));
            const program = this.program(defines);
            gl.useProgram(program.id);
            setUniforms(gl, program, uniforms);
            gl.viewport(0, 0, columns, rows);
            gl.drawArrays(gl.TRIANGLES, 0, 3);
            read();
        } finally {
            gl.bindFramebuffer(gl.FRAMEBUFFER, framebufferBefore);
            gl.viewport(viewportBefore[0], viewportBefore[1], viewportBefore[2], viewportBefore[3]);
            gl.useProgram(restore.id);
        }
    }

    private targetOf(columns: number, rows: number): WebGLFramebuffer {
        const gl = this.gl;
        if (this.target?.columns === columns && this.target.rows === rows) return this.target.framebuffer;
        if (this.target) {
            gl.deleteFramebuffer(this.target.framebuffer);
            gl.deleteTexture(this.target.texture);
        }
        const texture = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, texture);
        gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, columns, rows);
        const framebuffer = gl.createFramebuffer();
        gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
        this.target = { texture, framebuffer, columns, rows };
        return framebuffer;
    }

    private program(defines: Defines): Program {
        const composed = composeShader(this.scene, defines);
        let program = this.programs.get(composed.source);
        if (!program) {
            program = createProgram(this.gl, composeShader(fullscreenVertex), composed);
            this.programs.set(composed.source, program);
        }
        return program;
    }
}
