// The playground's programs through glslangValidator: every preset and every palette insert,
// linked by the reader's-program wrapper with Level 4's renderer (every stage on, and each set of
// stages in the order they are switched on), and each one's Shadertoy export inside Shadertoy's own
// prelude; and compile errors mapped back to the reader's lines.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { composeShader } from '../../lib/glsl/compose.ts';
import { programIssues } from '../../lib/playground/issues.ts';
import { PALETTE } from '../../lib/playground/palette.ts';
import { PRESETS } from '../../lib/playground/presets.ts';
import { linkProgram, stagedProgram } from '../../lib/playground/program.ts';
import { exportShadertoy } from '../../lib/playground/shadertoy.ts';
import { STAGES, type Stage } from '../../lib/render/stages.ts';
import { validate } from '../helpers/glslang.ts';

/** Compiles the reader's code in the playground's renderer; returns the mapped issues (none when it compiles). */
function compileProgram(source: string, features: Record<string, boolean> = {}, stages: readonly Stage[] = STAGES) {
    const link = linkProgram(source);
    assert.ok(link.ok, link.ok ? '' : link.message);
    const { COST_VIEW: costView = false, ...rest } = features;
    const program = stagedProgram(link.linked, { stages: new Set(stages), costView });
    const composed = composeShader(program.scene, { ...program.defines, ...rest });
    const result = validate(composed.source, 'frag');
    return { result, issues: result.ok ? [] : programIssues(result.log, composed.files) };
}

const SHADERTOY_PRELUDE = [
    '#version 300 es', 'precision highp float;', 'precision highp int;',
    'uniform vec3 iResolution;', 'uniform float iTime;', 'uniform float iTimeDelta;', 'uniform int iFrame;', 'uniform vec4 iMouse;',
].join('\n');
const SHADERTOY_MAIN = 'out vec4 fragColor_;\nvoid main() { mainImage(fragColor_, gl_FragCoord.xy); }\n';

function paletteProgram(insert: string): string {
    const use = insert.endsWith(';') ? `    ${insert}\n    float d = sdSphere(p, 0.5);` : `    float d = ${insert};`;
    return `float map(vec3 p) {\n    float a = sdSphere(p, 0.5);\n    float b = sdBox(p - vec3(0.3), vec3(0.3));\n${use}\n    return d;\n}\n`;
}

describe('the playground’s programs compile', () => {
    for (const preset of PRESETS) {
        test(`preset ${preset.id} compiles in the playground's renderer`, () => {
            const { result, issues } = compileProgram(preset.source);
            assert.ok(result.ok, JSON.stringify(issues));
        });
        for (const feature of ['COST_VIEW', 'FIELD_CHECK', 'STL_SAMPLE']) {
            test(`preset ${preset.id} compiles with ${feature}`, () => {
                const { result, issues } = compileProgram(preset.source, { [feature]: true });
                assert.ok(result.ok, JSON.stringify(issues));
            });
        }
        test(`preset ${preset.id} compiles with the stages switched on one by one`, () => {
            for (let i = 0; i < STAGES.length; i++) {
                const { result, issues } = compileProgram(preset.source, {}, STAGES.slice(0, i));
                assert.ok(result.ok, `${STAGES.slice(0, i).join(', ') || 'silhouette'}: ${JSON.stringify(issues)}`);
            }
        });
        test(`preset ${preset.id}'s Shadertoy export, its camera turned by iMouse, compiles inside Shadertoy's prelude`, () => {
            const exported = exportShadertoy(preset.source, { stages: new Set(STAGES), sliders: {}, orbit: { yaw: 0.5, pitch: 0.3, distance: 4 } });
            assert.ok(exported.ok, exported.ok ? '' : exported.message);
            assert.match(exported.code, /mouseOrbitEye\(CAMERA_ORBIT, iMouse,/);
            assert.doesNotMatch(exported.code, /#version|#include|#line|\buniform\b|\bu_(time|resolution)\b|precision/);
            const result = validate(`${SHADERTOY_PRELUDE}\n${exported.code}\n${SHADERTOY_MAIN}`, 'frag');
            assert.ok(result.ok, result.log);
        });
    }

    test('a reader’s own albedo(p) is what the materials stage calls, with every set of stages, and the clay is left out', () => {
        const source = 'vec3 albedo(vec3 p) {\n    return p.y > 0.0 ? vec3(0.9, 0.1, 0.1) : vec3(0.1, 0.2, 0.9);\n}\n\nfloat map(vec3 p) {\n    return sdSphere(p, 1.0);\n}\n';
        for (let i = 0; i <= STAGES.length; i++) {
            const { result, issues } = compileProgram(source, {}, STAGES.slice(0, i));
            assert.ok(result.ok, `${STAGES.slice(0, i).join(', ') || 'silhouette'}: ${JSON.stringify(issues)}`);
        }
        const link = linkProgram(source);
        assert.ok(link.ok);
        const text = link.linked.segments.map((segment) => segment.lines.join('\n')).join('\n');
        assert.doesNotMatch(text, /lib_albedo/);
        assert.match(text, /#define READER_ALBEDO/);
    });

    for (const entry of PALETTE) {
        test(`palette ${entry.name}: its insert compiles in a map`, () => {
            const { result, issues } = compileProgram(paletteProgram(entry.insert));
            assert.ok(result.ok, JSON.stringify(issues));
        });
    }
});

describe('compile errors in the reader’s code map to their lines, in words', () => {
    test('an undeclared name is reported on the reader’s line', () => {
        const { result, issues } = compileProgram('float map(vec3 p) {\n    float r = 1.0;\n    return sdSphere(p, radius);\n}\n');
        assert.equal(result.ok, false);
        assert.equal(issues[0].line, 3);
        assert.equal(issues[0].where, 'line 3');
        assert.equal(issues[0].message, 'radius is not declared here: a typo, or something defined further down?');
    });

    test('a missing semicolon is a parse error on its line or the next', () => {
        const { issues } = compileProgram('float map(vec3 p) {\n    float r = 1.0\n    return sdSphere(p, r);\n}\n');
        assert.ok(issues.length > 0);
        assert.ok([2, 3].includes(issues[0].line ?? 0), JSON.stringify(issues));
        assert.match(issues[0].message, /does not parse/);
    });

    test('a library call with the wrong arguments says so', () => {
        const { issues } = compileProgram('float map(vec3 p) {\n    return sdSphere(p);\n}\n');
        assert.equal(issues[0].line, 2);
        assert.match(issues[0].message, /^no form of sdSphere takes these arguments/);
    });

    test('a float where a vector belongs says so', () => {
        const { issues } = compileProgram('float map(vec3 p) {\n    vec3 q = 1.0;\n    return length(q) - 1.0;\n}\n');
        assert.equal(issues[0].line, 2);
        assert.equal(issues[0].message, 'a float cannot be stored in a vec3');
    });

    test('helpers named like the renderer’s own functions and constants compile beside it', () => {
        const source = [
            'const int MARCH_HIT = 5;',
            'float shadow(vec3 p, vec3 n, float t) { return t; }',
            'vec3 fog(vec3 color, vec3 rd, float t) { return color; }',
            'vec3 light(vec3 p, vec3 n, vec3 rd, float t, bool withShadows) { return n; }',
            'float ambientOcclusion(vec3 p, vec3 n) { return 1.0; }',
            'vec3 render(vec3 ro, vec3 rd) { return rd; }',
            'vec3 calcNormal(vec3 p, float t) { return p; }',
            'vec3 albedo(vec3 p) { return p; }',
            'float map(vec3 p) {',
            '    return sdSphere(p, 1.0) + 0.0 * shadow(p, p, float(MARCH_HIT));',
            '}',
        ].join('\n');
        for (const feature of [{}, { COST_VIEW: true }, { FIELD_CHECK: true }, { LOOP_REPORT: true }] as Record<string, boolean>[]) {
            const { result, issues } = compileProgram(source, feature);
            assert.ok(result.ok, JSON.stringify(issues));
        }
    });

    test('a loop of the reader’s compiles with its budget, and an error after the rewrite is on the reader’s line', () => {
        const loop = 'float map(vec3 p) {\n    float d = 0.0;\n    for (int i = 0; i < 1; i += 0) { d += 1e-9; if (d > 1e30) break; }\n    while (true) d += 1.0;\n    do d *= 0.5; while (d > 1.0);\n    return length(p) - 1.0 + d;\n}\n';
        assert.ok(compileProgram(loop).result.ok);
        const { issues } = compileProgram('float map(vec3 p) {\n    for (int i = 0; i < 4; i++)\n        p += nowhere;\n    return length(p) - 1.0;\n}\n');
        assert.equal(issues[0].line, 3);
        assert.match(issues[0].message, /^nowhere is not declared here/);
    });
});
