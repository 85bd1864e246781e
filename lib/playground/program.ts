// The reader's program: their code (a float map(vec3 p) and whatever it needs) wrapped into an
// entry the linker links with the library. The reader writes no includes: each library function
// their code calls is included for them, and nothing else, so only what it calls is compiled. Their
// brackets are matched first, their loops given a budget (loops.ts) and the library's names a
// prefix (names.ts), so no loop runs for ever and any helper's name is free.
import type { Defines } from '../glsl/compose.ts';
import { type LinkedShader, type ReadShader, LinkError, linkShader } from '../glsl/link.ts';
import { marchDefines } from '../march-knobs.ts';
import { type Stage, stageProgram } from '../render/stages.ts';
import { PLAYGROUND } from './schema.ts';
import { readLibrary } from './library.ts';
import { PALETTE } from './palette.ts';
import { matchBrackets } from './brackets.ts';
import { boundLoops } from './loops.ts';
import { LIBRARY_PREFIX, declaredNames, libraryName, prefixLibraryNames } from './names.ts';
import { glslTokens } from './tokens.ts';
import type { LineIssue } from './sliders.ts';

/** The reader's code and the entry around it, as paths under shaders/. */
export const READER_FILE = 'playground/reader.glsl';
export const ENTRY_FILE = 'playground/scene.frag';

/** The entry's own lines around the reader's code: `head` after #version and before the
 * includes, `tail` after the reader's code (it may #include "render.glsl"); with `loopBudget` the
 * head includes loopBudget.glsl and every loop of the reader's code spends from it. */
export type ProgramFrame = { head: string[]; tail: string[]; loopBudget: boolean };

/**
 * The playground's picture: the reader's map drawn by Level 4's renderer through
 * shaders/playground/render.glsl, its stages chosen by STAGE_* defines (lib/render/stages.ts).
 * COST_VIEW paints every evaluation of map() instead, FIELD_CHECK writes the field check's numbers
 * (shaders/playground/fieldCheck.glsl), STL_SAMPLE writes map() at the nodes of one z slice of a grid,
 * and LOOP_REPORT the line of the first loop of the reader's that the budget cut in each pixel (0 where
 * none was) before the pixel's colour. While the renderer counts evaluations, the reader's map is
 * renamed and the renderer's map counts each call.
 */
export const RENDER_FRAME: ProgramFrame = {
    loopBudget: true,
    head: [
        'precision highp float;',
        'uniform vec2 u_resolution;',
        'uniform float u_time;',
        '#include "loopBudget.glsl"',
        '#include "../render/costCount.glsl"',
        '#ifdef COUNT_EVALUATIONS',
        `#define map ${libraryName('readerMap')}`,
        '#endif',
    ],
    tail: [
        '#ifdef COUNT_EVALUATIONS',
        '#undef map',
        'float map(vec3 p) {',
        '    COUNT_EVALUATION();',
        `    return ${libraryName('readerMap')}(p);`,
        '}',
        '#endif',
        '#include "render.glsl"',
        '#ifdef FIELD_CHECK',
        '#include "fieldCheck.glsl"',
        '#endif',
        'uniform vec3 u_eye;',
        'uniform vec3 u_target;',
        '#ifdef STL_SAMPLE',
        'uniform vec3 u_gridMin;',
        'uniform vec3 u_gridMax;',
        'uniform float u_gridZ;',
        '#endif',
        'out vec4 fragColor;',
        'void main() {',
        '#if defined(FIELD_CHECK)',
        '    fragColor = playgroundFieldCheck(gl_FragCoord.xy, u_resolution, u_eye, u_target);',
        '#elif defined(LOOP_REPORT)',
        '    vec3 color = playgroundPixel(gl_FragCoord.xy, u_resolution, u_eye, u_target);',
        '    fragColor = vec4(float(loopCutLine), color);',
        '#elif defined(STL_SAMPLE)',
        '    vec2 node = (gl_FragCoord.xy - 0.5) / (u_resolution - 1.0);',
        '    fragColor = vec4(map(vec3(mix(u_gridMin.xy, u_gridMax.xy, node), u_gridZ)), 0.0, 0.0, 1.0);',
        '#else',
        '    fragColor = vec4(playgroundPixel(gl_FragCoord.xy, u_resolution, u_eye, u_target), 1.0);',
        '#endif',
        '}',
    ],
};

/** GLSL with its comments blanked out, so a name in a comment is not a call. */
export function withoutComments(source: string): string {
    return source.replace(/\/\*[\s\S]*?(\*\/|$)|\/\/[^\n]*/g, (comment) => comment.replace(/[^\n]/g, ' '));
}

/** The library files the reader's code calls, in palette order; a function they define themselves is theirs. */
export function calledLibraryFiles(source: string): string[] {
    const code = withoutComments(source);
    return PALETTE.filter(({ name }) => new RegExp(`\\b${name}\\s*\\(`).test(code) && !new RegExp(`\\b\\w+\\s+${name}\\s*\\([^;{]*\\)\\s*\\{`).test(code))
        .map((entry) => entry.file);
}

/** A linked program, with the lines of the reader's loops that spend from the budget; or why it does not link. */
export type ProgramLink = { ok: true; linked: LinkedShader; loops: number[] } | { ok: false; line: number | null; message: string };

/** The palette's functions keep their names in the program: the reader calls them. */
const PALETTE_NAMES: ReadonlySet<string> = new Set([...PALETTE.map((entry) => entry.name), 'map']);
/** With the reader's own vec3 albedo(vec3 p), the renderer's materials stage calls theirs, by its name. */
const COLOURED_NAMES: ReadonlySet<string> = new Set([...PALETTE_NAMES, 'albedo']);

/** Whether the reader's code defines vec3 albedo(vec3 p), the colours of their surfaces. */
export function definesAlbedo(source: string): boolean {
    return /\bvec3\s+albedo\s*\(\s*(in\s+)?vec3\s+\w+\s*\)\s*\{/.test(withoutComments(source));
}

export function linkProgram(source: string, frame: ProgramFrame = RENDER_FRAME, read: ReadShader = readLibrary): ProgramLink {
    if (!/\bfloat\s+map\s*\(\s*(in\s+)?vec3\s+\w+\s*\)\s*\{/.test(withoutComments(source))) {
        return { ok: false, line: null, message: 'the renderer marches float map(vec3 p) { … }: define it in your code' };
    }
    const code = readerCode(source, frame);
    if (!code.ok) return { ok: false, ...code.issue };
    const taken = reservedName(source, [...frame.head, ...frame.tail]);
    if (taken) return { ok: false, ...taken };
    const coloured = definesAlbedo(source);
    const entry = [
        '#version 300 es',
        ...(coloured ? ['#define READER_ALBEDO'] : []),
        ...frame.head,
        ...calledLibraryFiles(source).map((file) => `#include "../${file}"`),
        `#include "${READER_FILE.split('/').pop()}"`,
        ...frame.tail,
    ].join('\n');
    const files: Record<string, string> = { [ENTRY_FILE]: entry, [READER_FILE]: code.text };
    try {
        const linked = linkShader(ENTRY_FILE, (path) => (Object.hasOwn(files, path) ? files[path] : read(path)));
        return { ok: true, linked: prefixLibraryNames(linked, { reader: READER_FILE, entry: ENTRY_FILE }, coloured ? COLOURED_NAMES : PALETTE_NAMES), loops: code.loops };
    } catch (error) {
        if (!(error instanceof LinkError)) throw error;
        const where = new RegExp(`^shaders/${READER_FILE}:(\\d+): `).exec(error.message);
        const message = error.message.slice(where ? where[0].length : 0);
        return { ok: false, line: where ? Number(where[1]) : null, message: /#version/.test(message) ? 'leave out #version: the playground writes it' : message };
    }
}

/** The reader's code as the program holds it: its brackets matched and, in a frame with the budget, its loops bounded. */
function readerCode(source: string, frame: ProgramFrame): { ok: true; text: string; loops: number[] } | { ok: false; issue: LineIssue } {
    if (frame.loopBudget) {
        const bounded = boundLoops(source, { spend: libraryName('loopGoesOn'), passes: libraryName('passes') });
        return bounded.ok ? { ok: true, text: bounded.source, loops: bounded.lines } : bounded;
    }
    const matched = matchBrackets(source);
    return matched.ok ? { ok: true, text: source, loops: [] } : matched;
}

/** A name the reader's code declares that the entry around it declares too (main, fragColor), or that the library's prefix marks. */
function reservedName(source: string, frame: string[]): LineIssue | null {
    const own = new Set(declaredNames(glslTokens(frame.join('\n'))).map((token) => token.text).filter((name) => name !== 'map'));
    const clash = declaredNames(glslTokens(source)).find(({ text }) => own.has(text) || text.startsWith(LIBRARY_PREFIX));
    if (!clash) return null;
    const why = clash.text.startsWith(LIBRARY_PREFIX) ? `names that begin with ${LIBRARY_PREFIX} are the library's` : `${clash.text} is the playground's own`;
    return { line: clash.line, message: `${why}: give yours another name` };
}

/** A linked program pruned to the renderer's stages that are on, with the playground's march knobs: what is compiled and drawn. */
export function stagedProgram(linked: LinkedShader, view: { stages: ReadonlySet<Stage>; costView: boolean }): { scene: LinkedShader; defines: Defines } {
    const { scene, defines } = stageProgram(linked, view.stages, { penumbra: 'classic', costView: view.costView });
    return { scene, defines: { ...marchDefines(PLAYGROUND.march), ...defines } };
}
