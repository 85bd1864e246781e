import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { type Program, setUniforms } from '../../lib/gl/program.ts';
import { ProgramCache } from '../../widgets/base/programs.ts';
import { linkShader } from '../../lib/glsl/link.ts';

// A context that only records the uniform calls made through it.
function recordingContext() {
    const calls: string[] = [];
    const record = (kind: string) => (location: { name: string }, v: ArrayLike<number>) => calls.push(`${kind} ${location.name} ${Array.from(v).join(',')}`);
    const gl = {
        FLOAT: 1, FLOAT_VEC2: 2, FLOAT_VEC3: 3, FLOAT_VEC4: 4, INT: 5, BOOL: 6, INT_VEC2: 7,
        uniform1fv: record('1f'), uniform2fv: record('2f'), uniform3fv: record('3f'), uniform4fv: record('4f'), uniform1iv: record('1i'), uniform2iv: record('2i'),
    };
    return { gl: gl as unknown as WebGL2RenderingContext, calls };
}

function programWith(types: Record<string, number>): Program {
    const uniforms = new Map(Object.entries(types).map(([name, type]) => [name, { location: { name } as unknown as WebGLUniformLocation, type, value: null }]));
    return { id: {} as WebGLProgram, uniforms };
}

describe('setting uniforms', () => {
    test('a value the program already holds is not sent again; a changed one is', () => {
        const { gl, calls } = recordingContext();
        const program = programWith({ u_resolution: 2, u_k: 1, u_on: 6 });
        setUniforms(gl, program, { u_resolution: [850, 425], u_k: 0.25, u_on: true, u_removed: 3 });
        assert.deepEqual(calls, ['2f u_resolution 850,425', '1f u_k 0.25', '1i u_on 1']);
        calls.length = 0;
        setUniforms(gl, program, { u_resolution: [850, 425], u_k: 0.3, u_on: true });
        assert.deepEqual(calls, ['1f u_k 0.3']);
        calls.length = 0;
        setUniforms(gl, program, { u_resolution: [425, 850], u_k: 0.3, u_on: false });
        assert.deepEqual(calls, ['2f u_resolution 425,850', '1i u_on 0']);
    });

    test('an array the caller changes in place after setting it is sent again', () => {
        const { gl, calls } = recordingContext();
        const program = programWith({ u_eye: 3 });
        const eye = [0, 1, 2];
        setUniforms(gl, program, { u_eye: eye });
        eye[1] = 5;
        setUniforms(gl, program, { u_eye: eye });
        assert.deepEqual(calls, ['3f u_eye 0,1,2', '3f u_eye 0,5,2']);
    });

    test('-0 after 0 is sent, as GL keeps the sign; a NaN held is a value like any other', () => {
        const { gl, calls } = recordingContext();
        const program = programWith({ u_x: 1 });
        for (const x of [0, -0, -0, Number.NaN, Number.NaN, 1]) setUniforms(gl, program, { u_x: x });
        assert.deepEqual(calls, ['1f u_x 0', '1f u_x 0', '1f u_x NaN', '1f u_x 1']);
    });
});

describe('the program cache', () => {
    const scene = linkShader('e.frag', (p) => (p === 'e.frag' ? '#version 300 es\nvoid main() {}' : undefined));
    const other = linkShader('f.frag', (p) => (p === 'f.frag' ? '#version 300 es\nvoid main() {}' : undefined));
    const gl = {} as WebGL2RenderingContext;

    test('equal defines in a new object find the same entry; another value, name or scene another', () => {
        const cache = new ProgramCache();
        const first = cache.entry(gl, scene, { MAX_STEPS: '64', STEP_COST_VIEW: true });
        assert.equal(cache.entry(gl, scene, { STEP_COST_VIEW: true, MAX_STEPS: '64' }), first);
        const more = cache.entry(gl, scene, { MAX_STEPS: '65', STEP_COST_VIEW: true });
        assert.notEqual(more, first);
        assert.match(more.composed.source, /#define MAX_STEPS 65\n/);
        assert.notEqual(cache.entry(gl, scene, { MAX_STEPS: '64', DEBUG: true }), first);
        assert.notEqual(cache.entry(gl, other, { MAX_STEPS: '64', STEP_COST_VIEW: true }), first);
        assert.equal(cache.entry(gl, scene, { MAX_STEPS: '64', STEP_COST_VIEW: true }), first, 'kept while under the cache size');
    });

    test('defines the caller changes in place after asking find the entry for what they say now', () => {
        const cache = new ProgramCache();
        const defines: Record<string, string | boolean> = { MAX_STEPS: '64' };
        const first = cache.entry(gl, scene, defines);
        defines.MAX_STEPS = '65';
        const changed = cache.entry(gl, scene, defines);
        assert.notEqual(changed, first);
        assert.match(changed.composed.source, /#define MAX_STEPS 65\n/);
    });

    test('after a lost context the same request composes a new entry', () => {
        const cache = new ProgramCache();
        const first = cache.entry(gl, scene, {});
        cache.clear();
        assert.notEqual(cache.entry(gl, scene, {}), first);
    });
});
