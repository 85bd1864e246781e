// Reads a small float picture back from the GPU: a scene compiled with one more define draws into an
// RGBA32F target of columns × rows pixels, one per item measured (such as a needle), and its values
// come back as numbers. The caller's framebuffer, viewport and program are restored afterwards.
import { type Defines, composeShader } from '../../lib/glsl/compose.ts';
import type { LinkedShader } from '../../lib/glsl/link.ts';
import { type Program, type UniformValue, createProgram, setUniforms } from '../../lib/gl/program.ts';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';

export class FloatReadback {
    private readonly programs = new Map<string, Program>();

    constructor(private readonly gl: WebGL2RenderingContext, private readonly scene: LinkedShader) {}

    /** Whether this GPU can render into a float target at all. */
    get available(): boolean {
        return this.gl.getExtension('EXT_color_buffer_float') !== null;
    }

    /** Draws the scene with `defines` into columns × rows float pixels and returns them, rows bottom-up, RGBA. */
    read(defines: Defines, uniforms: Record<string, UniformValue>, columns: number, rows: number, restore: Program): Float32Array {
        const gl = this.gl;
        const framebufferBefore = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
        const viewportBefore = gl.getParameter(gl.VIEWPORT) as Int32Array;
        const texture = gl.createTexture();
        const framebuffer = gl.createFramebuffer();
        try {
            gl.bindTexture(gl.TEXTURE_2D, texture);
            gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, columns, rows);
            gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
            gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
            const program = this.program(defines);
            gl.useProgram(program.id);
            setUniforms(gl, program, uniforms);
            gl.viewport(0, 0, columns, rows);
            gl.drawArrays(gl.TRIANGLES, 0, 3);
            const data = new Float32Array(columns * rows * 4);
            gl.readPixels(0, 0, columns, rows, gl.RGBA, gl.FLOAT, data);
            return data;
        } finally {
            gl.bindFramebuffer(gl.FRAMEBUFFER, framebufferBefore);
            gl.viewport(viewportBefore[0], viewportBefore[1], viewportBefore[2], viewportBefore[3]);
            gl.useProgram(restore.id);
            gl.deleteFramebuffer(framebuffer);
            gl.deleteTexture(texture);
        }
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
