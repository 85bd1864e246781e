// The bare page of the benchmark (tests/pages/bare.html): one canvas that runs a widget's composed
// shader at the widget's size with nothing else on the page, so the widget's own frame can be
// compared with the cost of its shader alone.
export type UniformSnapshot = { name: string; type: number; value: number[] };

export type BareRequest = { vertex: string; fragment: string; uniforms: UniformSnapshot[]; width: number; height: number; frames: number };

export type BareResult = { frameMs: number[]; compileMs: number };

declare global {
    interface Window {
        bareFrames: (request: BareRequest) => BareResult;
    }
}

function compile(gl: WebGL2RenderingContext, vertex: string, fragment: string): WebGLProgram {
    const program = gl.createProgram();
    for (const [type, source] of [[gl.VERTEX_SHADER, vertex], [gl.FRAGMENT_SHADER, fragment]] as const) {
        const shader = gl.createShader(type)!;
        gl.shaderSource(shader, source);
        gl.compileShader(shader);
        gl.attachShader(program, shader);
    }
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(`link failed: ${gl.getProgramInfoLog(program)}`);
    return program;
}

function setUniform(gl: WebGL2RenderingContext, location: WebGLUniformLocation, type: number, v: number[]): void {
    switch (type) {
        case gl.FLOAT: gl.uniform1fv(location, v); break;
        case gl.FLOAT_VEC2: gl.uniform2fv(location, v); break;
        case gl.FLOAT_VEC3: gl.uniform3fv(location, v); break;
        case gl.FLOAT_VEC4: gl.uniform4fv(location, v); break;
        case gl.FLOAT_MAT3: gl.uniformMatrix3fv(location, false, v); break;
        case gl.FLOAT_MAT4: gl.uniformMatrix4fv(location, false, v); break;
        case gl.INT_VEC2: gl.uniform2iv(location, v); break;
        case gl.INT_VEC3: gl.uniform3iv(location, v); break;
        case gl.INT_VEC4: gl.uniform4iv(location, v); break;
        default: gl.uniform1iv(location, v); // int, bool and sampler units
    }
}

window.bareFrames = (request) => {
    const canvas = document.createElement('canvas');
    canvas.width = request.width;
    canvas.height = request.height;
    document.body.append(canvas);
    const gl = canvas.getContext('webgl2', { antialias: false, premultipliedAlpha: false, preserveDrawingBuffer: false })!;
    // A comment unique to this run keeps any program cache from answering for the driver.
    const start = performance.now();
    compile(gl, request.vertex, `${request.fragment}// compile ${Math.random()}\n`);
    const compileMs = performance.now() - start;
    const program = compile(gl, request.vertex, request.fragment);
    gl.useProgram(program);
    for (const uniform of request.uniforms) {
        const location = gl.getUniformLocation(program, uniform.name);
        if (location) setUniform(gl, location, uniform.type, uniform.value);
    }
    gl.viewport(0, 0, request.width, request.height);
    const pixel = new Uint8Array(4);
    const frameMs: number[] = [];
    for (let i = 0; i < request.frames; i++) {
        const begin = performance.now();
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        frameMs.push(performance.now() - begin);
    }
    canvas.remove();
    return { frameMs, compileMs };
};
