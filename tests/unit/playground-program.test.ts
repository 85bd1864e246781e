// The reader's program without a GPU: slider annotations, the library calls found in the code,
// the entry the wrapper links, link errors on the reader's lines, and messages in words.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { inWords } from '../../lib/playground/issues.ts';
import { ENTRY_FILE, READER_FILE, calledLibraryFiles, linkProgram, withoutComments } from '../../lib/playground/program.ts';
import { shadertoySource } from '../../lib/playground/shadertoy.ts';
import { MAX_SLIDERS, clampSlider, parseSliders } from '../../lib/playground/sliders.ts';

describe('slider annotations', () => {
    test('a well-formed line is a slider with its range and default', () => {
        const { sliders, issues } = parseSliders('// a comment\nuniform float radius; // slider 0.2 1.5 1.0\nfloat map(vec3 p) { return 0.0; }');
        assert.deepEqual(sliders, [{ name: 'radius', min: 0.2, max: 1.5, value: 1, line: 2 }]);
        assert.deepEqual(issues, []);
    });

    test('a default outside the range is clamped into it', () => {
        const { sliders } = parseSliders('uniform float k; // slider 0 1 7\nuniform float j; //slider -2 -1 -5');
        assert.deepEqual(sliders.map((s) => s.value), [1, -2]);
    });

    test('malformed annotations are reported on their lines, and give no slider', () => {
        const source = [
            'uniform float a; // slider 0 1',
            'uniform float b; // slider 1 0 0.5',
            'uniform float c; // slider x 1 0.5',
            'uniform float d;',
            'uniform vec3 e; // slider 0 1 0.5',
            'uniform float u_time;',
            'uniform float f; // slider 0 1 0.5',
            'uniform float f; // slider 0 2 0.5',
            'uniform float g; // slider 0 Infinity 0.5',
            'uniform float h // slider 0 1 0.5',
        ].join('\n');
        const { sliders, issues } = parseSliders(source);
        assert.deepEqual(sliders.map((s) => s.name), ['f']);
        assert.deepEqual(issues.map((i) => i.line), [1, 2, 3, 4, 5, 6, 8, 9, 10]);
        assert.match(issues[0].message, /three numbers/);
        assert.match(issues[1].message, /MIN below MAX/);
        assert.match(issues[3].message, /no slider/);
        assert.match(issues[4].message, /only float uniforms/);
        assert.match(issues[5].message, /playground's own/);
        assert.match(issues[6].message, /already has a slider, on line 7/);
    });

    test(`at most ${MAX_SLIDERS} sliders`, () => {
        const source = Array.from({ length: MAX_SLIDERS + 2 }, (_, i) => `uniform float k${i}; // slider 0 1 0.5`).join('\n');
        const { sliders, issues } = parseSliders(source);
        assert.equal(sliders.length, MAX_SLIDERS);
        assert.deepEqual(issues.map((i) => i.line), [MAX_SLIDERS + 1, MAX_SLIDERS + 2]);
    });

    test('a value is clamped to the range, and anything not a finite number is the default', () => {
        const spec = { min: 0, max: 2, value: 1 };
        assert.deepEqual([5, -1, 1.5, NaN, Infinity, '1', null].map((x) => clampSlider(spec, x)), [2, 0, 1.5, 1, 1, 1, 1]);
    });
});

describe('library calls and the linked entry', () => {
    test('the library files called are found; names in comments and the reader’s own functions are not', () => {
        const source = [
            '// sdTorus(p, 1.0, 0.2) is for later',
            '/* opRepeat( */',
            'float sdBox(vec3 p, vec3 b) { return length(max(abs(p) - b, 0.0)); }',
            'float map(vec3 p) {',
            '    return opSmoothUnion(sdSphere(p, 1.0), sdBox (p, vec3(0.5)), 0.2);',
            '}',
        ].join('\n');
        assert.deepEqual(calledLibraryFiles(source), ['sdf/sdSphere.glsl', 'ops/opSmoothUnion.glsl']);
    });

    test('the linked program holds the reader’s code at its own line numbers and only the library it reaches', () => {
        const link = linkProgram('\nfloat map(vec3 p) {\n    return sdTorus(p, 1.0, 0.25);\n}\n');
        assert.ok(link.ok);
        const files = link.linked.files;
        assert.ok(files.includes('sdf/sdTorus.glsl') && files.includes('march/raymarch.glsl') && files.includes('light/softShadow.glsl'));
        assert.ok(!files.includes('sdf/sdSphere.glsl') && !files.includes('sdf/sdBox.glsl'));
        assert.equal(files[0], ENTRY_FILE);
        const reader = link.linked.segments.find((segment) => segment.path === READER_FILE);
        assert.equal(reader?.firstLine, 1);
        assert.equal(reader?.lines[2], '    return sdTorus(p, 1.0, 0.25);');
        // The library comes before the reader's code, the renderer after it.
        const order = link.linked.segments.map((segment) => segment.path);
        assert.ok(order.indexOf('sdf/sdTorus.glsl') < order.indexOf(READER_FILE));
        assert.ok(order.indexOf(READER_FILE) < order.indexOf('march/raymarch.glsl'));
    });

    test('code without a map, with #version or with a missing include is refused with the reason and line', () => {
        const noMap = linkProgram('float field(vec3 p) { return length(p) - 1.0; }');
        assert.deepEqual(noMap.ok ? null : [noMap.line, /float map\(vec3 p\)/.test(noMap.message)], [null, true]);
        const version = linkProgram('#version 300 es\nfloat map(vec3 p) { return 0.0; }');
        assert.deepEqual(version.ok ? null : [version.line, version.message], [1, 'leave out #version: the playground writes it']);
        const include = linkProgram('float map(vec3 p) { return 0.0; }\n#include "nowhere.glsl"');
        assert.deepEqual(include.ok ? null : [include.line, include.message], [2, 'includes "shaders/playground/nowhere.glsl", which does not exist']);
    });
});

describe('brackets and names, before anything is compiled', () => {
    const refused = (source: string) => {
        const link = linkProgram(source);
        assert.equal(link.ok, false);
        return link.ok ? { line: null, message: '' } : { line: link.line, message: link.message };
    };

    test('a missing } is reported on the reader’s last line, naming the function it leaves open', () => {
        assert.deepEqual(refused('float map(vec3 p) {\n    return sdSphere(p, 1.0);\n\n'), { line: 2, message: 'map() is not closed: a } is missing at its end, or inside it (its { is on line 1)' });
        const inner = refused('float blob(vec3 p) {\n    if (p.x > 0.0) {\n        p.x = 0.0;\n    return length(p);\n}\nfloat map(vec3 p) { return blob(p); }');
        assert.deepEqual(inner, { line: 6, message: 'blob() is not closed: a } is missing at its end, or inside it (its { is on line 1)' });
    });

    test('a bracket closed by the wrong one, or closing nothing, is reported on its line', () => {
        assert.deepEqual(refused('float map(vec3 p) {\n    return sdSphere(p, 1.0;\n}'), { line: 2, message: 'this ( is not closed: a ) is missing before the } on line 3' });
        assert.deepEqual(refused('float map(vec3 p) { return abs(p.x]; }'), { line: 1, message: 'this ( is not closed: a ) is missing before the ] after it' });
        assert.deepEqual(refused('float map(vec3 p) {\n    return 1.0;\n}\n}'), { line: 4, message: 'this } closes nothing: one too many, or the { it closes is missing' });
        assert.equal(refused('#define OPEN (\nfloat map(vec3 p) { return OPEN 1.0); }').line, 1);
    });

    test('the reader’s helpers may take the renderer’s names; main, fragColor and the lib_ prefix are the playground’s', () => {
        const helpers = ['shadow', 'fog', 'light', 'render', 'calcNormal', 'ambientOcclusion', 'raymarch', 'background'];
        const source = `${helpers.map((name) => `float ${name}(vec3 p, vec3 n, float t) { return t; }`).join('\n')}\nfloat map(vec3 p) { return length(p) - 1.0; }`;
        const link = linkProgram(source);
        assert.ok(link.ok);
        const library = withoutComments(link.linked.segments.filter((segment) => segment.path !== READER_FILE).flatMap((segment) => segment.lines).join('\n'));
        assert.match(library, /\bvec3 lib_render\(vec3 ro, vec3 rd\)/);
        assert.match(library, /\blib_March lib_raymarch\(/);
        for (const name of helpers) assert.doesNotMatch(library, new RegExp(`(?<![.\\w])${name}\\s*\\(`), name);
        // The palette keeps its names, as the reader calls them.
        assert.ok(linkProgram('float map(vec3 p) { return sdMenger(p, 3); }').ok);
        assert.deepEqual(refused('float map(vec3 p) { return 0.0; }\nvoid main() {}'), { line: 2, message: "main is the playground's own: give yours another name" });
        assert.deepEqual(refused('vec4 fragColor;\nfloat map(vec3 p) { return 0.0; }'), { line: 1, message: "fragColor is the playground's own: give yours another name" });
        assert.match(refused('float lib_x = 1.0;\nfloat map(vec3 p) { return lib_x; }').message, /^names that begin with lib_ are the library's/);
    });
});

describe('messages in words', () => {
    test('the common glslang and ANGLE messages', () => {
        assert.equal(inWords("'foo' : undeclared identifier"), 'foo is not declared here: a typo, or something defined further down?');
        assert.equal(inWords("'=' :  cannot convert from ' const float' to ' temp highp 3-component vector of float'"), 'a float cannot be stored in a vec3');
        assert.equal(inWords("'=' : cannot convert from 'const highp 2-component vector of int' to 'highp 4X4 matrix of float'"), 'an ivec2 cannot be stored in a mat4');
        assert.equal(inWords("'assign' : cannot convert from 'const int' to 'highp float'"), 'an int cannot be stored in a float: write a float with its point, 1.0 rather than 1');
        assert.equal(inWords("'return' : function return is not matching type:"), 'the value returned is not of the type the function promises');
        assert.equal(
            inWords("'*' : wrong operand types - no operation '*' exists that takes a left-hand operand of type 'highp 3-component vector of float' and a right operand of type 'const int' (or there is no acceptable conversion)"),
            '* cannot combine a vec3 and an int: write a float with its point, 1.0 rather than 1',
        );
        assert.equal(inWords("'map' : function does not return a value: map"), 'map() ends without returning a value: every path through it needs a return');
        assert.equal(inWords("'w' : vector field selection out of range"), '.w asks for a component this vector does not have (a vec2 has x and y, a vec3 also z)');
        assert.equal(inWords("'' : syntax error, unexpected RETURN, expecting COMMA or SEMICOLON"), 'this line does not parse: a missing semicolon or bracket, here or just above?');
        assert.equal(inWords("'mix' : something new"), 'mix: something new');
    });
});

describe('the Shadertoy source', () => {
    test('sliders become consts at their values, clamped, and the frame uniforms Shadertoy’s inputs', () => {
        const source = 'uniform float r; // slider 0 2 1\nuniform float k; // slider 0 1 0.5\nfloat map(vec3 p) { return length(p) - r * (1.0 + 0.1 * sin(u_time)) + 0.0 * u_resolution.x; }';
        assert.equal(shadertoySource(source, { r: 5, k: 0.25 }),
            'const float r = 2.0;\nconst float k = 0.25;\nfloat map(vec3 p) { return length(p) - r * (1.0 + 0.1 * sin(iTime)) + 0.0 * iResolution.xy.x; }');
    });
});
