// A widget's compiled programs, one per scene and set of defines (a knob that changes a define
// compiles a new one), the fullscreen vertex shader beside each; the oldest goes past eight.
// Keyed by the scene and its define lines, so a frame composes the whole source only on a miss; a
// frame that asks for what the last one did (any knob that sets only uniforms) builds no key at all.
// A scene is known by identity: a widget that derives its scene (the renderer's stages pruned,
// lib/render/stages.ts) must hand back the same object for the same switches, or every frame compiles.
import { type ComposedShader, type Defines, composeShader, defineLines } from '../../lib/glsl/compose.ts';
import type { LinkedShader } from '../../lib/glsl/link.ts';
import { type Program, createProgram } from '../../lib/gl/program.ts';
import fullscreenVertex from '../../shaders/common/fullscreen.vert';

const PROGRAM_CACHE_SIZE = 8;

/** A scene composed for one set of defines, and its program once compiled. */
export type ProgramEntry = { readonly composed: ComposedShader; program: Program | null };

const sceneIds = new WeakMap<LinkedShader, number>();
let nextSceneId = 0;

function sceneId(scene: LinkedShader): number {
    let id = sceneIds.get(scene);
    if (id === undefined) sceneIds.set(scene, (id = nextSceneId++));
    return id;
}

export class ProgramCache {
    private readonly entries = new Map<string, ProgramEntry>();
    private last: { scene: LinkedShader; defines: Defines; entry: ProgramEntry } | null = null;

    /** The scene composed for these defines, composed only the first time they are asked for. */
    entry(gl: WebGL2RenderingContext, scene: LinkedShader, defines: Defines): ProgramEntry {
        const last = this.last;
        if (last?.scene === scene && sameDefines(last.defines, defines)) return last.entry;
        const key = `${sceneId(scene)}\n${defineLines(defines).join('\n')}`;
        let entry = this.entries.get(key);
        if (!entry) {
            entry = { composed: composeShader(scene, defines), program: null };
            this.entries.set(key, entry);
            if (this.entries.size > PROGRAM_CACHE_SIZE) this.evictOldest(gl);
        }
        this.last = { scene, defines: { ...defines }, entry }; // a copy: the caller may change its object later
        return entry;
    }

    /** Compiles the entry's program the first time it is used, and binds it. */
    use(gl: WebGL2RenderingContext, entry: ProgramEntry): Program {
        entry.program ??= createProgram(gl, composeShader(fullscreenVertex), entry.composed);
        gl.useProgram(entry.program.id);
        return entry.program;
    }

    /** Forgets every program: a lost context took them with it. */
    clear(): void {
        this.entries.clear();
        this.last = null;
    }

    private evictOldest(gl: WebGL2RenderingContext): void {
        const [key, entry] = this.entries.entries().next().value!;
        if (entry.program) gl.deleteProgram(entry.program.id);
        this.entries.delete(key);
    }
}

function sameDefines(a: Defines, b: Defines): boolean {
    const names = Object.keys(a);
    if (names.length !== Object.keys(b).length) return false;
    for (const name of names) if (a[name] !== b[name]) return false;
    return true;
}
