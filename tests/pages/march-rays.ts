// The numerics test page (tests/pages/march-rays.html): marches one ray per texel with
// shaders/tests/march-rays.frag and reads (t, steps, status) back from an RGBA32F target. The
// stiff suite and the benchmark drive it through window.marchRays.
import { type Defines, composeShader } from '../../lib/glsl/compose.ts';
import { type Program, type UniformValue, createProgram, setUniforms } from '../../lib/gl/program.ts';
import marchRaysScene from '../../shaders/tests/march-rays.frag';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';

export type RaysRequest = {
    width: number;
    height: number;
    /** xyz per ray, rows bottom-up, as float32 bytes in base64 (fast to hand across). */
    origins: string;
    directions: string;
};

export type MarchRaysRequest = {
    defines: Defines;
    uniforms: Record<string, UniformValue>;
    /** Frames to time after the one read back; 0 times none. */
    frames: number;
};

export type MarchRaysResult = {
    /** Per ray t, then steps · 4 + status, as float32 bytes in base64. */
    data: string;
    /** Wall time of each timed frame: draw, then a one-texel readback that waits for it. */
    frameMs: number[];
    compileMs: number;
};

declare global {
    interface Window {
        loadRays: (request: RaysRequest) => void;
        marchRays: (request: MarchRaysRequest) => MarchRaysResult;
        renderer: () => string;
    }
}

const gl = document.createElement('canvas').getContext('webgl2')!;
if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is missing');
const programs = new Map<string, Program>();
let rays: { width: number; height: number; origins: WebGLTexture; directions: WebGLTexture } | null = null;

function floatsToBase64(values: Float32Array): string {
    const bytes = new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(binary);
}

function base64ToFloats(text: string): Float32Array {
    const binary = atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
    return new Float32Array(bytes.buffer);
}

function floatTexture(width: number, height: number, xyz: Float32Array | null): WebGLTexture {
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    if (xyz) {
        const rgba = new Float32Array(width * height * 4);
        for (let i = 0; i < width * height; i++) rgba.set(xyz.slice(3 * i, 3 * i + 3), 4 * i);
        gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl.RGBA, gl.FLOAT, rgba);
    }
    return texture;
}

window.renderer = () => {
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
};

window.loadRays = (request) => {
    if (rays) for (const texture of [rays.origins, rays.directions]) gl.deleteTexture(texture);
    const { width, height } = request;
    rays = { width, height, origins: floatTexture(width, height, base64ToFloats(request.origins)), directions: floatTexture(width, height, base64ToFloats(request.directions)) };
};

window.marchRays = (request) => {
    if (!rays) throw new Error('loadRays first');
    const { width, height } = rays;
    const fragment = composeShader(marchRaysScene, request.defines);
    let compileMs = 0;
    let program = programs.get(fragment.source);
    if (!program) {
        const start = performance.now();
        program = createProgram(gl, composeShader(fullscreenVertex), fragment);
        compileMs = performance.now() - start;
        programs.set(fragment.source, program);
    }
    const target = floatTexture(width, height, null);
    const framebuffer = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
    gl.viewport(0, 0, width, height);
    gl.useProgram(program.id);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, rays.origins);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, rays.directions);
    gl.uniform1i(program.uniforms.get('u_origins')!.location, 0);
    gl.uniform1i(program.uniforms.get('u_directions')!.location, 1);
    setUniforms(gl, program, request.uniforms);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    const rgba = new Float32Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, rgba);
    const frameMs: number[] = [];
    const texel = new Float32Array(4);
    for (let i = 0; i < request.frames; i++) {
        const start = performance.now();
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, texel);
        frameMs.push(performance.now() - start);
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.deleteFramebuffer(framebuffer);
    gl.deleteTexture(target);
    const count = width * height;
    const packed = new Float32Array(2 * count);
    for (let i = 0; i < count; i++) {
        packed[i] = rgba[4 * i];
        packed[count + i] = rgba[4 * i + 1] * 4 + rgba[4 * i + 2];
    }
    return { data: floatsToBase64(packed), frameMs, compileMs };
};
