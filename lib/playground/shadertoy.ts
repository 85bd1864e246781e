// The reader's program for Shadertoy: one self-contained mainImage with the library functions it
// uses inlined by the linker and the renderer's stages that are on (only those), u_time and
// u_resolution as iTime and iResolution.xy, each slider a const at its current value and the
// orbit camera where the reader left it, which a drag with the mouse pressed turns (iMouse), as on the figure.
import { defineLines, glslFloat } from '../glsl/compose.ts';
import type { ReadShader } from '../glsl/link.ts';
import { shaderPath } from '../glsl/link.ts';
import { ORBIT_RATE, type Orbit } from '../scenes/fractals.ts';
import { PLAYGROUND_SCHEMA } from './schema.ts';
import { readLibrary } from './library.ts';
import type { Stage } from '../render/stages.ts';
import { ENTRY_FILE, READER_FILE, type ProgramLink, linkProgram, stagedProgram } from './program.ts';
import { clampSlider, parseSliders } from './sliders.ts';

export type ShadertoySettings = {
    /** The renderer's stages switched on. */
    stages: ReadonlySet<Stage>;
    /** Slider values by name; a missing or unreadable one is the slider's default. */
    sliders: Record<string, number>;
    /** The orbit round the origin as the reader left it. */
    orbit: Orbit;
};

const vecLiteral = (v: readonly number[]) => `vec${v.length}(${v.map(glslFloat).join(', ')})`;

/** The reader's code with each slider line a const at its value and the frame's uniforms as Shadertoy's inputs. */
export function shadertoySource(source: string, values: Record<string, number>): string {
    const { sliders } = parseSliders(source);
    const lines = source.split(/\r\n?|\n/);
    for (const slider of sliders) {
        lines[slider.line - 1] = `const float ${slider.name} = ${glslFloat(clampSlider(slider, values[slider.name]))};`;
    }
    return lines.join('\n').replace(/\bu_time\b/g, 'iTime').replace(/\bu_resolution\b/g, 'iResolution.xy');
}

export function exportShadertoy(source: string, settings: ShadertoySettings, read: ReadShader = readLibrary): { ok: true; code: string } | Exclude<ProgramLink, { ok: true }> {
    const { yaw, pitch, distance } = settings.orbit;
    const link = linkProgram(shadertoySource(source, settings.sliders), {
        loopBudget: false,
        head: [
            `const vec3 CAMERA_ORBIT = ${vecLiteral([yaw, pitch, distance])}; // yaw, pitch, distance`,
            `const float ORBIT_PER_PIXEL = ${glslFloat(ORBIT_RATE.perPixel)};`,
            `const vec2 PITCH_RANGE = ${vecLiteral([PLAYGROUND_SCHEMA.pitch.min, PLAYGROUND_SCHEMA.pitch.max])};`,
        ],
        tail: [
            '#include "render.glsl"',
            '#include "mouseOrbit.glsl"',
            'void mainImage(out vec4 fragColor, in vec2 fragCoord) {',
            '    vec3 eye = mouseOrbitEye(CAMERA_ORBIT, iMouse, ORBIT_PER_PIXEL, PITCH_RANGE);',
            '    fragColor = vec4(playgroundPixel(fragCoord, iResolution.xy, eye, vec3(0.0)), 1.0);',
            '}',
        ],
    }, read);
    if (!link.ok) return link;
    const { scene, defines } = stagedProgram(link.linked, { stages: settings.stages, costView: false });
    const out = ['// Made in the Signed Distance playground: paste into a new Shadertoy shader.', ...defineLines(defines)];
    scene.segments.forEach((segment, index) => {
        if (index > 0) out.push('');
        // Each library file opens with its own name; the reader's code and a file resumed after its includes get one.
        const name = segment.path === READER_FILE ? 'your code' : `${shaderPath(segment.path)}, continued`;
        if (segment.path !== ENTRY_FILE && !segment.lines[0]?.startsWith(`// ${shaderPath(segment.path)}`)) out.push(`// ${name}`);
        out.push(...segment.lines);
    });
    return { ok: true, code: out.join('\n') + '\n' };
}
