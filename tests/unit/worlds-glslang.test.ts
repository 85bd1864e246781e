// Level 5's two scenes through glslangValidator with every combination of their #ifdef features
// (tests/unit/glslang.test.ts tries each feature alone): the fractal, its bounding volume, the
// step-cost view and the raw readback together; the traced sphere with the cost readback.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { composeShader } from '../../lib/glsl/compose.ts';
import { linkShader } from '../../lib/glsl/link.ts';
import { mapCompileLog } from '../../lib/glsl/log.ts';
import { marchDefines } from '../../lib/march-knobs.ts';
import { ROOT } from '../helpers/browser.ts';

const SCENES: Record<string, string[]> = {
    'scenes/fractals.frag': ['FRACTAL_MENGER', 'BOUNDING_VOLUME', 'STEP_COST_VIEW', 'RAW_OUTPUT'],
    'scenes/reflections.frag': ['SPHERE_TRACED', 'COST_OUTPUT'],
};
const work = mkdtempSync(join(tmpdir(), 'glslang-worlds-'));

describe('glslangValidator accepts Level 5’s scenes with every combination of their features', () => {
    for (const [entry, features] of Object.entries(SCENES)) {
        const linked = linkShader(entry, (path) => readFileSync(join(ROOT, 'shaders', path), 'utf8'));
        test(`${entry} declares exactly these features`, () => {
            const declared = new Set(linked.segments.flatMap((s) => s.lines).flatMap((line) => /^\s*#\s*ifdef\s+(\w+)/.exec(line)?.[1] ?? []));
            assert.deepEqual([...declared].sort(), [...features].sort());
        });
        for (let mask = 0; mask < 1 << features.length; mask++) {
            const on = features.filter((_, i) => mask & (1 << i));
            test(`${entry} with ${on.length > 0 ? on.join(' + ') : 'no feature'}`, () => {
                const composed = composeShader(linked, { ...marchDefines({ maxSteps: 64, epsilon: 1e-3, far: 8 }), ...Object.fromEntries(on.map((f) => [f, true])) });
                const file = join(work, 'shader.frag');
                writeFileSync(file, composed.source);
                try {
                    execFileSync('glslangValidator', [file], { encoding: 'utf8' });
                } catch (error) {
                    assert.fail(mapCompileLog(String((error as { stdout?: string }).stdout ?? error).split('\n').slice(1).join('\n'), composed.files));
                }
            });
        }
    }
});
