// The normals benchmark page (tests/pages/normals.html): one surface point per texel, the normal of
// shaders/tests/normals.frag at each read back from an RGBA32F target, and a pass timed.
// scripts/bench/normals.ts drives it through window.estimateNormals and timeNormals.
import type { Defines } from '../../lib/glsl/compose.ts';
import { type UniformValue, setUniforms } from '../../lib/gl/program.ts';
import normalsScene from '../../shaders/tests/normals.frag';
import { base64ToFloats, floatTexture, floatsToBase64, programCache } from './float-io.ts';

export type NormalsRequest = {
    width: number;
    height: number;
    /** xyz per point, rows bottom-up, as float32 bytes in base64. */
    points: string;
    defines: Defines;
    uniforms: Record<string, UniformValue>;
    /** Timed passes after the one read back; their median comes back as gpuMs. */
    frames: number;
};

/** The normals, xyz per point as float32 bytes in base64, and the median time of one pass. */
export type NormalsResult = { normals: string; gpuMs: number };

declare global {
    interface Window {
        estimateNormals: (request: NormalsRequest) => NormalsResult;
    }
}

const gl = document.createElement('canvas').getContext('webgl2')!;
if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is missing');
const programFor = programCache(gl, normalsScene);

window.estimateNormals = (request) => {
    const { width, height } = request;
    const points = floatTexture(gl, width, height, base64ToFloats(request.points));
    const target = floatTexture(gl, width, height, null);
    const framebuffer = gl.createFramebuffer();
    try {
        gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
        gl.viewport(0, 0, width, height);
        const program = programFor(request.defines);
        gl.useProgram(program.id);
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, points);
        gl.uniform1i(program.uniforms.get('u_points')!.location, 0);
        setUniforms(gl, program, request.uniforms);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        const out = new Float32Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, out);
        const times: number[] = [];
        const texel = new Float32Array(4);
        for (let i = 0; i < request.frames; i++) {
            const start = performance.now();
            gl.drawArrays(gl.TRIANGLES, 0, 3);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, texel);
            times.push(performance.now() - start);
        }
        times.sort((a, b) => a - b);
        const normals = new Float32Array(width * height * 3);
        for (let i = 0; i < width * height; i++) normals.set(out.subarray(4 * i, 4 * i + 3), 3 * i);
        return { normals: floatsToBase64(normals), gpuMs: times.length ? times[Math.floor(times.length / 2)] : 0 };
    } finally {
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.deleteFramebuffer(framebuffer);
        gl.deleteTexture(target);
        gl.deleteTexture(points);
    }
};
