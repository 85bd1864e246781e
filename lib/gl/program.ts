// Compiles composed shaders into a program, mapping driver errors to shaders/<file>:<line>,
// and sets uniforms by name from plain numbers and arrays, skipping values the program already holds.
import type { ComposedShader } from '../glsl/compose.ts';
import { mapCompileLog } from '../glsl/log.ts';

export class ShaderError extends Error {
    override name = 'ShaderError';
}

export type UniformValue = number | boolean | readonly number[];

/** A uniform of a program, with the value last set through setUniforms (null before): GL keeps it with the program. */
export type Uniform = { location: WebGLUniformLocation; type: number; value: number[] | null };

export type Program = {
    id: WebGLProgram;
    uniforms: Map<string, Uniform>;
};

export function createProgram(gl: WebGL2RenderingContext, vertex: ComposedShader, fragment: ComposedShader): Program {
    const id = gl.createProgram();
    const shaders = [compileShader(gl, gl.VERTEX_SHADER, vertex), compileShader(gl, gl.FRAGMENT_SHADER, fragment)];
    for (const shader of shaders) gl.attachShader(id, shader);
    gl.linkProgram(id);
    for (const shader of shaders) gl.deleteShader(shader);
    if (!gl.getProgramParameter(id, gl.LINK_STATUS)) {
        const log = gl.getProgramInfoLog(id) ?? '';
        gl.deleteProgram(id);
        throw new ShaderError(`link failed: ${log.trim() || 'the driver gave no reason'}`);
    }
    const uniforms: Program['uniforms'] = new Map();
    const count = gl.getProgramParameter(id, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < count; i++) {
        const info = gl.getActiveUniform(id, i);
        const location = info && gl.getUniformLocation(id, info.name);
        if (info && location) uniforms.set(info.name.replace(/\[0\]$/, ''), { location, type: info.type, value: null });
    }
    return { id, uniforms };
}

function compileShader(gl: WebGL2RenderingContext, type: number, composed: ComposedShader): WebGLShader {
    const shader = gl.createShader(type);
    if (!shader) throw new ShaderError('the driver could not create a shader (is the context lost?)');
    gl.shaderSource(shader, composed.source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
        const log = gl.getShaderInfoLog(shader) ?? '';
        gl.deleteShader(shader);
        throw new ShaderError(mapCompileLog(log, composed.files) || 'compile failed and the driver gave no log');
    }
    return shader;
}

/**
 * Sets each named uniform the program uses; names the optimiser removed are skipped, and so are values
 * the program holds already: a frame after a knob moved sends the one uniform that changed.
 */
export function setUniforms(gl: WebGL2RenderingContext, program: Program, values: Record<string, UniformValue>): void {
    for (const name in values) {
        const uniform = program.uniforms.get(name);
        if (!uniform) continue;
        const value = values[name];
        const v = typeof value === 'boolean' ? [value ? 1 : 0] : typeof value === 'number' ? [value] : value;
        if (holds(uniform.value, v)) continue;
        switch (uniform.type) {
            case gl.FLOAT: gl.uniform1fv(uniform.location, v); break;
            case gl.FLOAT_VEC2: gl.uniform2fv(uniform.location, v); break;
            case gl.FLOAT_VEC3: gl.uniform3fv(uniform.location, v); break;
            case gl.FLOAT_VEC4: gl.uniform4fv(uniform.location, v); break;
            case gl.INT: case gl.BOOL: gl.uniform1iv(uniform.location, v.map(Math.round)); break;
            case gl.INT_VEC2: gl.uniform2iv(uniform.location, v.map(Math.round)); break;
            default: throw new ShaderError(`uniform ${name}: type 0x${uniform.type.toString(16)} is not supported`);
        }
        uniform.value = Array.from(v); // a copy: the caller may change its array before the next frame
    }
}

/** Whether the value last set equals this one, number for number (-0 and 0 apart, as GL keeps them). */
function holds(last: readonly number[] | null, value: readonly number[]): boolean {
    if (last === null || last.length !== value.length) return false;
    for (let i = 0; i < value.length; i++) if (!Object.is(last[i], value[i])) return false;
    return true;
}
