// The reader's program compiled on its own before it replaces the picture: a fragment shader the
// driver rejects gives its log, and the program that draws now stays on screen.
import type { ComposedShader } from '../../lib/glsl/compose.ts';
import type { LinkedShader } from '../../lib/glsl/link.ts';
import type { LineIssue } from '../../lib/playground/sliders.ts';
import { type ProgramIssue, programIssues } from '../../lib/playground/issues.ts';
import { type ProgramLink, linkProgram } from '../../lib/playground/program.ts';

/** The driver's log for a fragment source that does not compile, or null when it does. */
export function fragmentLog(gl: WebGL2RenderingContext, composed: ComposedShader): ProgramIssue[] | null {
    const shader = gl.createShader(gl.FRAGMENT_SHADER);
    if (!shader) return null; // a lost context: the program waits for the restored one
    gl.shaderSource(shader, composed.source);
    gl.compileShader(shader);
    const ok = gl.getShaderParameter(shader, gl.COMPILE_STATUS) as boolean;
    const log = ok ? '' : (gl.getShaderInfoLog(shader) ?? '');
    gl.deleteShader(shader);
    return ok ? null : programIssues(log, composed.files);
}

/** A link failure as the editor's issue. */
export function linkIssue(link: Exclude<ProgramLink, { ok: true }>): ProgramIssue {
    return { line: link.line, where: link.line === null ? 'your code' : `line ${link.line}`, message: link.message };
}

/** The sliders' notes (a uniform without a slider, a range the wrong way round) as the editor's issues. */
export function sliderIssues(issues: LineIssue[]): ProgramIssue[] {
    return issues.map(({ line, message }) => ({ line, where: `line ${line}`, message }));
}

/** A program the playground can draw: the reader's source, its linked shader and the lines of its loops. */
export type Running = { source: string; linked: LinkedShader; loops: readonly number[] };

/** The source linked, or null when it does not link. */
export function linked(source: string): Running | null {
    const link = linkProgram(source);
    return link.ok ? { source, linked: link.linked, loops: link.loops } : null;
}
