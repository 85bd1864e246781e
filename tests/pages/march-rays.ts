// The numerics test page (tests/pages/march-rays.html): marches one ray per texel with
// shaders/tests/march-rays.frag and reads (t, steps, status) back from an RGBA32F target. The
// stiff suite and the benchmark drive it through window.loadRays, marchRays and timeMarches.
import type { Defines } from '../../lib/glsl/compose.ts';
import { type Program, type UniformValue, setUniforms } from '../../lib/gl/program.ts';
import marchRaysScene from '../../shaders/tests/march-rays.frag';
import { base64ToFloats, floatTexture, floatsToBase64, programCache } from './float-io.ts';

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
};

export type MarchRaysResult = {
    /** Per ray t, then steps · 4 + status, as float32 bytes in base64. */
    data: string;
};

declare global {
    interface Window {
        loadRays: (request: RaysRequest) => void;
        marchRays: (request: MarchRaysRequest) => MarchRaysResult;
        timeMarches: (requests: MarchRaysRequest[], frames: number) => number[][];
        renderer: () => string;
    }
}

const gl = document.createElement('canvas').getContext('webgl2')!;
if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is missing');
const programFor = programCache(gl, marchRaysScene);
let rays: { width: number; height: number; origins: WebGLTexture; directions: WebGLTexture } | null = null;

window.renderer = () => {
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
};

window.loadRays = (request) => {
    if (rays) for (const texture of [rays.origins, rays.directions]) gl.deleteTexture(texture);
    const { width, height } = request;
    rays = { width, height, origins: floatTexture(gl, width, height, base64ToFloats(request.origins)), directions: floatTexture(gl, width, height, base64ToFloats(request.directions)) };
};

/** Binds the program, the loaded rays and the request's uniforms, ready to draw. */
function bind(program: Program, request: MarchRaysRequest): void {
    gl.useProgram(program.id);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, rays!.origins);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, rays!.directions);
    gl.uniform1i(program.uniforms.get('u_origins')!.location, 0);
    gl.uniform1i(program.uniforms.get('u_directions')!.location, 1);
    setUniforms(gl, program, request.uniforms);
}

/** Runs `use` with a float target of the rays' size bound, then frees it. */
function withTarget<T>(use: () => T): T {
    const { width, height } = rays!;
    const target = floatTexture(gl, width, height, null);
    const framebuffer = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
    gl.viewport(0, 0, width, height);
    try {
        return use();
    } finally {
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.deleteFramebuffer(framebuffer);
        gl.deleteTexture(target);
    }
}

/** One timed frame: draw, then a one-texel readback that waits for it. */
function timeFrame(): number {
    const texel = new Float32Array(4);
    const start = performance.now();
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, texel);
    return performance.now() - start;
}

window.marchRays = (request) => {
    if (!rays) throw new Error('loadRays first');
    const { width, height } = rays;
    const program = programFor(request.defines);
    return withTarget(() => {
        bind(program, request);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        const rgba = new Float32Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, rgba);
        const count = width * height;
        const packed = new Float32Array(2 * count);
        for (let i = 0; i < count; i++) {
            packed[i] = rgba[4 * i];
            packed[count + i] = rgba[4 * i + 1] * 4 + rgba[4 * i + 2];
        }
        return { data: floatsToBase64(packed) };
    });
};

// Frames of several programs taken in turn, so a load that comes and goes on the machine falls on
// all of them alike; one warm-up frame each first.
window.timeMarches = (requests, frames) => {
    if (!rays) throw new Error('loadRays first');
    const compiled = requests.map((request) => programFor(request.defines));
    return withTarget(() => {
        const times = requests.map((): number[] => []);
        for (let round = -1; round < frames; round++) {
            requests.forEach((request, i) => {
                bind(compiled[i], request);
                const ms = timeFrame();
                if (round >= 0) times[i].push(ms);
            });
        }
        return times;
    });
};
