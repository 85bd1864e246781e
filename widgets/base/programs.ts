// A widget's compiled programs, one per composed fragment source (a knob that changes a define
// compiles a new one), the fullscreen vertex shader beside each; the oldest goes past eight.
import type { ComposedShader } from '../../lib/glsl/compose.ts';
import { composeShader } from '../../lib/glsl/compose.ts';
import { type Program, createProgram } from '../../lib/gl/program.ts';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';

const PROGRAM_CACHE_SIZE = 8;

export class ProgramCache {
    private readonly programs = new Map<string, Program>();

    /** Compiles (or takes from the cache) and binds the program for this fragment source. */
    use(gl: WebGL2RenderingContext, fragment: ComposedShader): Program {
        let program = this.programs.get(fragment.source);
        if (!program) {
            program = createProgram(gl, composeShader(fullscreenVertex), fragment);
            this.programs.set(fragment.source, program);
            if (this.programs.size > PROGRAM_CACHE_SIZE) this.evictOldest(gl);
        }
        gl.useProgram(program.id);
        return program;
    }

    /** Forgets every program: a lost context took them with it. */
    clear(): void {
        this.programs.clear();
    }

    private evictOldest(gl: WebGL2RenderingContext): void {
        const [source, program] = this.programs.entries().next().value!;
        gl.deleteProgram(program.id);
        this.programs.delete(source);
    }
}
