// The light benchmark's page (tests/pages/light-bench.html): Level 4's renderer program for any set
// of stages and shadow knobs, drawn at an exact size into an RGBA32F target. scripts/bench/light.ts
// reads its shadow values and evaluation counts back and times its frames.
import { composeShader } from '../../lib/glsl/compose.ts';
import { type Program, createProgram, setUniforms } from '../../lib/gl/program.ts';
import { type Penumbra, type Stage, stageProgram } from '../../lib/render/stages.ts';
import { HERO } from '../../lib/scenes/hero.ts';
import { marchDefines } from '../../lib/march-knobs.ts';
import rendererScene from '../../shaders/scenes/renderer.frag';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';
import { renderOffscreen } from '../../widgets/base/offscreen.ts';

export type LightRequest = {
    width: number;
    height: number;
    stages: Stage[];
    penumbra: Penumbra;
    k: number;
    shadowSteps: number;
    /** RAW_OUTPUT, COST_OUTPUT …: what the target receives instead of colour. */
    debug: string[];
};

declare global {
    interface Window {
        readLight: (request: LightRequest) => number[];
        meanLight: (request: LightRequest) => number[];
        timeLight: (request: LightRequest, frames: number) => number[];
        renderer: () => string;
    }
}

const gl = document.createElement('canvas').getContext('webgl2')!;
if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is missing');
const programs = new Map<string, Program>();

window.renderer = () => {
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
};

function bind(request: LightRequest): void {
    const { scene, defines } = stageProgram(rendererScene, request.stages, { penumbra: request.penumbra, costView: false });
    const debug = Object.fromEntries(request.debug.map((name) => [name, true]));
    const fragment = composeShader(scene, { ...marchDefines(HERO.march), ...defines, ...debug });
    let program = programs.get(fragment.source);
    if (!program) {
        program = createProgram(gl, composeShader(fullscreenVertex), fragment);
        programs.set(fragment.source, program);
    }
    gl.useProgram(program.id);
    setUniforms(gl, program, {
        u_resolution: [request.width, request.height], u_time: HERO.stillTime,
        u_shadowK: request.k, u_shadowSteps: request.shadowSteps, u_shadowOffset: 1,
    });
}

/** Draws into an RGBA32F target of the request's size; the target is read back whole when `draw` returns. */
function drawLight(request: LightRequest, draw: () => void): Float32Array {
    return renderOffscreen(gl, request.width, request.height, true, () => {
        gl.viewport(0, 0, request.width, request.height);
        bind(request);
        draw();
    }).data as Float32Array;
}

window.readLight = (request) => Array.from(drawLight(request, () => gl.drawArrays(gl.TRIANGLES, 0, 3)));

/** The four channels' means over the target (COST_OUTPUT: evaluations per pixel by stage). */
window.meanLight = (request) => {
    const data = window.readLight(request);
    const sums = [0, 0, 0, 0];
    for (let i = 0; i < data.length; i++) sums[i % 4] += data[i];
    return sums.map((sum) => sum / (request.width * request.height));
};

/** Milliseconds per frame, each frame waited for by a one-texel readback; the first (compile) frame is not counted. */
window.timeLight = (request, frames) => {
    const texel = new Float32Array(4);
    const frame = () => {
        const start = performance.now();
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, texel);
        return performance.now() - start;
    };
    let times: number[] = [];
    drawLight(request, () => {
        frame();
        times = Array.from({ length: frames }, frame);
    });
    return times;
};
