import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { composeShader, glslFloat, glslInt } from '../../lib/glsl/compose.ts';
import { linkShader } from '../../lib/glsl/link.ts';
import { mapCompileLog } from '../../lib/glsl/log.ts';
import { marchDefines } from '../../lib/march-knobs.ts';

describe('composing a shader', () => {
    test('the three knobs are set by name, after #version', () => {
        const linked = linkShader('e.frag', (p) => (p === 'e.frag' ? '#version 300 es\nvoid main() {}' : undefined));
        const source = composeShader(linked, marchDefines({ maxSteps: 128, epsilon: 1e-3, far: 20 })).source;
        assert.match(source, /^#version 300 es\n#define MAX_STEPS 128\n#define SURFACE_EPSILON 0\.001\n#define FAR_LIMIT 20\.0\n/);
    });

    test('a switched-off feature is left out, a switched-on one is a bare define', () => {
        const linked = linkShader('e.frag', (p) => (p === 'e.frag' ? '#version 300 es\nvoid main() {}' : undefined));
        const source = composeShader(linked, { STEP_COST_VIEW: true, DEBUG: false }).source;
        assert.match(source, /#define STEP_COST_VIEW\n/);
        assert.doesNotMatch(source, /DEBUG/);
    });

    test('knob values outside their range are clamped before they reach GLSL', () => {
        const defines = marchDefines({ maxSteps: 1e9, epsilon: -1, far: Number.NaN });
        assert.deepEqual(defines, { MAX_STEPS: '1024', SURFACE_EPSILON: '0.0', FAR_LIMIT: '0.1' });
    });

    test('glslFloat always writes a float literal that GLSL parses as float', () => {
        assert.equal(glslFloat(1), '1.0');
        assert.equal(glslFloat(0), '0.0');
        assert.equal(glslFloat(-2.5), '-2.5');
        assert.equal(glslFloat(1e-4), '1.0e-4');
        assert.equal(glslFloat(1.5e-5), '1.5e-5');
        assert.equal(glslFloat(1e7), '1.0e7');
        assert.equal(Number(glslFloat(0.1 + 0.2)), 0.3);
        assert.throws(() => glslFloat(Number.POSITIVE_INFINITY), RangeError);
        assert.equal(glslInt(12.6), '13');
    });
});

describe('mapping a compile log', () => {
    test('source-string numbers become shaders/<file>:<line>', () => {
        const log = "ERROR: 2:14: 'foo' : undeclared identifier\nERROR: 0:3: 'x' : syntax error\n";
        assert.equal(
            mapCompileLog(log, ['shaders/scenes/a.frag', 'shaders/march/raymarch.glsl']),
            "shaders/march/raymarch.glsl:14: error: 'foo' : undeclared identifier\ndefines:3: error: 'x' : syntax error",
        );
    });
});
