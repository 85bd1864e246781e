// Every labelled primitive and operator against its label: |∇f| sampled by central differences in
// float64 never exceeds the declared L (+ 1e-3), an exact field has |∇f| = 1 wherever it is
// smooth outside, and each GLSL file's header says what its registry entry says.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import type { FieldLabel } from '../../lib/labels.ts';
import { operatorLabels } from '../../lib/ops.ts';
import { primitiveLabels } from '../../lib/sdf.ts';
import type { Vec } from '../../lib/vec.ts';
import { ROOT } from '../helpers/root.ts';
import { seededRandom } from '../helpers/random.ts';

const SAMPLES = 4000;
const BOX = 2; // points are drawn in [−2, 2]^dims, the scale every example is built at
const H = 1e-6;

function gradientLength(f: (p: Vec) => number, p: number[]): number {
    let sum = 0;
    for (let axis = 0; axis < p.length; axis++) {
        const plus = p.slice();
        const minus = p.slice();
        plus[axis] += H;
        minus[axis] -= H;
        sum += ((f(plus) - f(minus)) / (2 * H)) ** 2;
    }
    return Math.sqrt(sum);
}

const registries: [string, Record<string, FieldLabel>][] = [['primitive', primitiveLabels], ['operator', operatorLabels]];

describe('every labelled field keeps its Lipschitz promise', () => {
    for (const [kind, labels] of registries) {
        for (const [name, label] of Object.entries(labels)) {
            test(`${kind} ${name} (${label.kind}, L = ${label.lipschitz}): |∇f| ≤ L·(1 + 1e-3) everywhere sampled`, () => {
                const random = seededRandom(name.length * 7919 + 17);
                let worst = 0;
                let worstAt: number[] = [];
                for (let i = 0; i < SAMPLES; i++) {
                    const p = Array.from({ length: label.dims }, () => (2 * random() - 1) * BOX);
                    const g = gradientLength(label.example, p);
                    if (g > worst) [worst, worstAt] = [g, p];
                }
                assert.ok(worst <= label.lipschitz * (1 + 1e-3), `|∇f| = ${worst} at (${worstAt.join(', ')})`);
                assert.ok(worst > 0.5 * label.lipschitz, `the example looks flat: |∇f| at most ${worst}`);
            });

            if (label.kind === 'exact') {
                test(`${kind} ${name} is exact: |∇f| = 1 at almost every sampled point outside`, () => {
                    const random = seededRandom(name.length * 104729 + 3);
                    let outside = 0;
                    let unit = 0;
                    for (let i = 0; i < SAMPLES; i++) {
                        const p = Array.from({ length: label.dims }, () => (2 * random() - 1) * BOX);
                        if (label.example(p) <= 0) continue;
                        outside++;
                        if (Math.abs(gradientLength(label.example, p) - 1) <= 1e-3) unit++;
                    }
                    assert.ok(outside > SAMPLES / 10, `only ${outside} samples outside`);
                    assert.ok(unit >= 0.99 * outside, `|∇f| ≠ 1 at ${outside - unit} of ${outside} outside samples`);
                });
            }
        }
    }
});

describe('GLSL headers match the registries', () => {
    for (const [kind, labels, dir] of [['primitive', primitiveLabels, 'sdf'], ['operator', operatorLabels, 'ops']] as const) {
        const files = readdirSync(join(ROOT, 'shaders', dir)).filter((f) => f.endsWith('.glsl'));
        for (const file of files) {
            const name = file.replace(/\.glsl$/, '');
            test(`shaders/${dir}/${file} has a ${kind} registry entry with its header's label`, () => {
                const source = readFileSync(join(ROOT, 'shaders', dir, file), 'utf8');
                const header = /\/\*\s*(exact|bound),\s*L\s*=\s*([0-9.e+-]+)\s*\.\s*use:/.exec(source);
                // A field that stretches space states its constant as a formula of its arguments.
                const stretching = /\/\*\s*not a bound,\s*L\s*=\s*[^.]+\.\s*use:/.exec(source);
                assert.ok(header || stretching, 'no "/* exact|bound, L = … . use:" or "/* not a bound, L = formula. use:" header');
                const label = labels[name];
                assert.ok(label, `no entry ${name} in the ${kind} labels`);
                if (stretching) {
                    assert.equal(label.kind, 'not-a-bound');
                    assert.ok(label.lipschitz > 1, `a field that is not a bound declares L = ${label.lipschitz}`);
                    return;
                }
                assert.equal(label.kind, header![1]);
                assert.equal(label.lipschitz, Number(header![2]));
            });
        }
        test(`every ${kind} registry entry has its shaders/${dir} file`, () => {
            const names = new Set(files.map((f) => f.replace(/\.glsl$/, '')));
            assert.deepEqual(Object.keys(labels).filter((name) => !names.has(name)), []);
        });
    }
});
