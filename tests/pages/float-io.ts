// What the GPU test pages share: float arrays to and from base64 (how they cross page.evaluate
// quickly), a float RGBA texture holding xyz triples, and programs cached by their composed source.
import { createProgram, type Program } from '../../lib/gl/program.ts';
import { type Defines, composeShader } from '../../lib/glsl/compose.ts';
import type { LinkedShader } from '../../lib/glsl/link.ts';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';

export function floatsToBase64(values: Float32Array): string {
    const bytes = new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(binary);
}

export function base64ToFloats(text: string): Float32Array {
    const binary = atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
    return new Float32Array(bytes.buffer);
}

/** A nearest-filtered RGBA32F texture, filled from xyz triples (w = 0) or left empty as a render target. */
export function floatTexture(gl: WebGL2RenderingContext, width: number, height: number, xyz: Float32Array | null): WebGLTexture {
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    if (xyz) {
        const rgba = new Float32Array(width * height * 4);
        for (let i = 0; i < width * height; i++) rgba.set(xyz.subarray(3 * i, 3 * i + 3), 4 * i);
        gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl.RGBA, gl.FLOAT, rgba);
    }
    return texture;
}

/** Compiles each composed source once on this context. */
export function programCache(gl: WebGL2RenderingContext, scene: LinkedShader): (defines: Defines) => Program {
    const programs = new Map<string, Program>();
    return (defines) => {
        const fragment = composeShader(scene, defines);
        let program = programs.get(fragment.source);
        if (!program) {
            program = createProgram(gl, composeShader(fullscreenVertex), fragment);
            programs.set(fragment.source, program);
        }
        return program;
    };
}
