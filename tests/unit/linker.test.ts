import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { LinkError, linkShader } from '../../lib/glsl/link.ts';
import { composeShader } from '../../lib/glsl/compose.ts';

function files(tree: Record<string, string>) {
    return (path: string) => tree[path];
}

const linkedText = (entry: string, tree: Record<string, string>) =>
    linkShader(entry, files(tree)).segments.flatMap((s) => s.lines).join('\n');

describe('the GLSL linker', () => {
    test('splices an included file in place of its #include line', () => {
        const text = linkedText('scenes/a.frag', {
            'scenes/a.frag': '#version 300 es\nfloat before;\n#include "../sdf/s.glsl"\nfloat after;',
            'sdf/s.glsl': 'float s;',
        });
        assert.equal(text, 'float before;\nfloat s;\nfloat after;');
    });

    test('a shared dependency is spliced once, before its first user', () => {
        const linked = linkShader('e.frag', files({
            'e.frag': '#version 300 es\n#include "a.glsl"\n#include "b.glsl"\nvoid main() {}',
            'a.glsl': '#include "common.glsl"\nfloat a;',
            'b.glsl': '#include "common.glsl"\nfloat b;',
            'common.glsl': 'float common;',
        }));
        assert.deepEqual(linked.files, ['e.frag', 'a.glsl', 'common.glsl', 'b.glsl']);
        const text = linked.segments.flatMap((s) => s.lines);
        assert.deepEqual(text, ['float common;', 'float a;', 'float b;', 'void main() {}']);
    });

    test('only files the entry reaches are spliced', () => {
        const linked = linkShader('e.frag', files({ 'e.frag': '#version 300 es\n#include "used.glsl"', 'used.glsl': 'float u;', 'unused.glsl': 'float x;' }));
        assert.deepEqual(linked.files, ['e.frag', 'used.glsl']);
    });

    test('resolves includes relative to the including file', () => {
        const linked = linkShader('scenes/x.frag', files({
            'scenes/x.frag': '#version 300 es\n#include "../march/raymarch.glsl"',
            'march/raymarch.glsl': '#include "march.glsl"\nfloat r;',
            'march/march.glsl': 'float m;',
        }));
        assert.deepEqual(linked.files, ['scenes/x.frag', 'march/raymarch.glsl', 'march/march.glsl']);
    });

    test('fails on a cycle, naming the chain', () => {
        assert.throws(
            () => linkShader('e.frag', files({ 'e.frag': '#version 300 es\n#include "a.glsl"', 'a.glsl': '#include "b.glsl"', 'b.glsl': '#include "a.glsl"' })),
            (error: Error) => error instanceof LinkError && error.message === 'include cycle: shaders/a.glsl → shaders/b.glsl → shaders/a.glsl',
        );
    });

    test('fails on a missing file, naming the file and line that asked for it', () => {
        assert.throws(
            () => linkShader('e.frag', files({ 'e.frag': '#version 300 es\nfloat x;\n#include "gone.glsl"' })),
            (error: Error) => error.message === 'shaders/e.frag:3: includes "shaders/gone.glsl", which does not exist',
        );
    });

    test('fails on an include that climbs out of shaders/', () => {
        assert.throws(() => linkShader('e.frag', files({ 'e.frag': '#version 300 es\n#include "../../etc/passwd"' })), /points outside shaders\//);
    });

    test('keeps #version first and refuses it anywhere else', () => {
        const composed = composeShader(linkShader('e.frag', files({ 'e.frag': '#version 300 es\nvoid main() {}' })), { MAX_STEPS: '64' });
        assert.match(composed.source, /^#version 300 es\n#define MAX_STEPS 64\n/);
        assert.throws(() => linkShader('e.frag', files({ 'e.frag': '#version 300 es\n#include "a.glsl"', 'a.glsl': '#version 300 es' })), /#version belongs on the first line/);
        assert.throws(() => linkShader('e.frag', files({ 'e.frag': 'void main() {}' })), /must start with #version/);
    });

    test('writes #line markers that resume each file at its own line numbers', () => {
        const composed = composeShader(linkShader('e.frag', files({
            'e.frag': '#version 300 es\nfloat a;\n#include "lib.glsl"\nfloat b;',
            'lib.glsl': '// header\nfloat lib;',
        })));
        assert.equal(composed.source, '#version 300 es\n#line 2 1\nfloat a;\n#line 1 2\n// header\nfloat lib;\n#line 4 1\nfloat b;\n');
        assert.deepEqual(composed.files, ['shaders/e.frag', 'shaders/lib.glsl']);
    });

    test('an include line may carry a trailing comment', () => {
        assert.equal(linkedText('e.frag', { 'e.frag': '#version 300 es\n#include "a.glsl" // for a\nx', 'a.glsl': 'a' }), 'a\nx');
    });
});
