// Every composed shader through glslangValidator: a CPU-only compile check of each scene with the
// knobs set and with each of its optional features switched on in turn.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { type Defines, composeShader } from '../../lib/glsl/compose.ts';
import { linkShader } from '../../lib/glsl/link.ts';
import { mapCompileLog } from '../../lib/glsl/log.ts';
import { marchDefines } from '../../lib/march-knobs.ts';
import { ROOT } from '../helpers/root.ts';
import { validate } from '../helpers/glslang.ts';

const SHADERS = join(ROOT, 'shaders');
const read = (path: string) => (existsSync(join(SHADERS, path)) ? readFileSync(join(SHADERS, path), 'utf8') : undefined);
const entries = [
    ...readdirSync(join(SHADERS, 'scenes')).map((f) => `scenes/${f}`),
    ...readdirSync(join(SHADERS, 'tests')).map((f) => `tests/${f}`),
    ...['common', 'draw'].flatMap((dir) => readdirSync(join(SHADERS, dir)).filter((f) => /\.(frag|vert)$/.test(f)).map((f) => `${dir}/${f}`)),
];
const knobs = marchDefines({ maxSteps: 64, epsilon: 1e-3, far: 20 });

describe('glslangValidator accepts every composed shader', () => {
    for (const entry of entries) {
        const linked = linkShader(entry, read);
        // Features are #ifdef switches; an #ifndef only gives a value (SCENE, MAP_LIPSCHITZ) its default.
        const features = [...new Set(linked.segments.flatMap((s) => s.lines).flatMap((line) => /^\s*#\s*ifdef\s+(\w+)/.exec(line)?.[1] ?? []))]
            .filter((name) => !(name in knobs));
        const variants: [string, Defines][] = [['as shipped', knobs], ...features.map((f): [string, Defines] => [f, { ...knobs, [f]: true }])];
        for (const [name, defines] of variants) {
            test(`${entry} (${name})`, () => {
                const composed = composeShader(linked, defines);
                const result = validate(composed.source, entry.endsWith('.vert') ? 'vert' : 'frag');
                assert.ok(result.ok, mapCompileLog(result.log.split('\n').slice(1).join('\n'), composed.files));
            });
        }
    }

    test('a compile error maps back to the library file and line that hold it', () => {
        const tree: Record<string, string> = {
            'e.frag': '#version 300 es\nprecision highp float;\n#include "lib/broken.glsl"\nout vec4 c;\nvoid main() { c = vec4(f()); }',
            'lib/broken.glsl': '// two lines of header\n// before the body\nfloat f() { return undeclaredName; }',
        };
        const composed = composeShader(linkShader('e.frag', (p) => tree[p]));
        const result = validate(composed.source, 'frag');
        assert.equal(result.ok, false);
        assert.match(mapCompileLog(result.log, composed.files), /^shaders\/lib\/broken\.glsl:3: error: 'undeclaredName' : undeclared identifier/m);
    });
});
