// The renderer's stages: what each needs, and the program pruned to the stages on. A stage that is
// off leaves none of its functions in the composed source; every cumulative set of stages and every
// stage alone passes glslangValidator after pruning; line markers still map to the stage files.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { type Defines, composeShader } from '../../lib/glsl/compose.ts';
import { linkShader } from '../../lib/glsl/link.ts';
import { pruneFeatures } from '../../lib/glsl/prune.ts';
import { STAGES, type Stage, activeStages, stageProgram, waitsFor, withNeeds } from '../../lib/render/stages.ts';
import { marchDefines } from '../../lib/march-knobs.ts';
import { HERO } from '../../lib/scenes/hero.ts';
import { ROOT } from '../helpers/browser.ts';

const SHADERS = join(ROOT, 'shaders');
const read = (path: string) => (existsSync(join(SHADERS, path)) ? readFileSync(join(SHADERS, path), 'utf8') : undefined);
const scene = linkShader('scenes/renderer.frag', read);
const work = mkdtempSync(join(tmpdir(), 'stages-'));

function compose(on: Stage[], penumbra: 'classic' | 'improved' = 'classic', costView = false) {
    const program = stageProgram(scene, on, { penumbra, costView });
    return composeShader(program.scene, { ...marchDefines(HERO.march), ...program.defines });
}

/** The functions each stage's own files define, which must be absent while it is off. */
const STAGE_FUNCTIONS: Partial<Record<Stage, string[]>> = {
    lambert: ['float lambert('],
    hardShadow: ['float hardShadow(', 'float shadow(', 'shadow(p, n, m.t)'],
    softShadow: ['float softShadow('],
    occlusion: ['float ambientOcclusion(', 'ambientOcclusion(p, n)'],
    materials: ['vec3 albedo(', 'float highlight('],
    reflection: ['vec3 reflection(', 'bool mirrorAt('],
    skyFog: ['vec3 fog(vec3 color, vec3 rd, float t) {\n    float haze'],
    toneMap: ['vec3 toneMap('],
};

describe('the renderer\'s stages', () => {
    test('a stage brings what it needs; a stage whose need is off waits for it and takes no part', () => {
        assert.deepEqual([...withNeeds(['softShadow'])].sort(), ['hardShadow', 'lambert', 'normals', 'softShadow']);
        assert.deepEqual([...activeStages(new Set(STAGES.filter((s) => s !== 'lambert')))], ['normals', 'skyFog', 'toneMap'], 'without Lambert every lit stage waits');
        assert.deepEqual([...activeStages(new Set(STAGES.filter((s) => s !== 'toneMap')))].length, STAGES.length - 1, 'nothing waits for the tone map');
        const on = new Set<Stage>(['normals', 'hardShadow', 'softShadow', 'skyFog']);
        assert.deepEqual([...activeStages(on)], ['normals', 'skyFog']);
        assert.equal(waitsFor('softShadow', on), 'lambert');
        assert.equal(waitsFor('normals', on), null);
    });

    test('a stage\'s functions are absent from the composed source while it is off, and present while on', () => {
        for (const [stage, functions] of Object.entries(STAGE_FUNCTIONS) as [Stage, string[]][]) {
            const without = compose([...activeStages(new Set(STAGES.filter((s) => s !== stage)))]).source;
            // The soft shadow replaces the hard one's march, so each is checked with nothing above it.
            const withIt = compose(stage === 'hardShadow' ? [...withNeeds([stage])] : [...STAGES]).source;
            for (const name of functions) {
                assert.ok(!without.includes(name), `${stage} off, yet ${name} is in the source`);
                assert.ok(withIt.includes(name), `${stage} on, yet ${name} is missing`);
            }
        }
        assert.ok(!compose([...STAGES]).source.includes('softShadowImproved('));
        assert.ok(compose([...STAGES], 'improved').source.includes('softShadowImproved('));
        assert.ok(!compose([...STAGES], 'improved').source.includes('float softShadow('));
        assert.ok(!compose(['normals'], 'improved').source.includes('softShadowImproved('), 'the penumbra needs the soft shadow');
    });

    test('the source grows line by line as stages are switched on in order, with no decided switch left in it', () => {
        let previous = compose([]).source.split('\n').length;
        for (let i = 1; i <= STAGES.length; i++) {
            const source = compose(STAGES.slice(0, i)).source;
            const lines = source.split('\n').length;
            assert.ok(lines > previous, `${STAGES[i - 1]}: ${lines} lines, no more than ${previous}`);
            assert.doesNotMatch(source, /#\s*ifn?def\s+(STAGE_\w+|PENUMBRA_IMPROVED|COST_VIEW)\b/);
            previous = lines;
        }
    });

    test('the same stages give the same program object, so a frame finds its compiled program by identity', () => {
        const first = stageProgram(scene, ['softShadow'], { penumbra: 'classic', costView: false }).scene;
        assert.equal(stageProgram(scene, ['normals', 'softShadow'], { penumbra: 'classic', costView: false }).scene, first);
        assert.notEqual(stageProgram(scene, ['softShadow'], { penumbra: 'improved', costView: false }).scene, first);
    });

    test('pruning keeps each kept line under its own file and line number', () => {
        const pruned = stageProgram(scene, ['normals', 'lambert'], { penumbra: 'classic', costView: false }).scene;
        for (const segment of pruned.segments) {
            const original = read(segment.path)!.split('\n');
            segment.lines.forEach((line, i) => assert.equal(line, original[segment.firstLine - 1 + i], `${segment.path}:${segment.firstLine + i}`));
        }
    });

    test('pruning decides only its own names, reads #else, and follows a #define of a decided name', () => {
        const tree: Record<string, string> = {
            'e.frag': '#version 300 es\n#ifdef A\n#define B\na\n#else\nnot a\n#endif\n#ifdef B\nb\n#endif\n#ifdef OTHER\nother\n#endif',
        };
        const linked = linkShader('e.frag', (p) => tree[p]);
        const kept = (on: string[]) => pruneFeatures(linked, new Set(['A', 'B']), new Set(on)).segments.flatMap((s) => s.lines);
        assert.deepEqual(kept(['A']), ['a', 'b', '#ifdef OTHER', 'other', '#endif']);
        assert.deepEqual(kept([]), ['not a', '#ifdef OTHER', 'other', '#endif']);
    });

    const validate = (source: string) => {
        const file = join(work, 'shader.frag');
        writeFileSync(file, source);
        try {
            execFileSync('glslangValidator', [file], { encoding: 'utf8' });
            return '';
        } catch (error) {
            return String((error as { stdout?: string }).stdout ?? error);
        }
    };
    const combos: [string, Stage[], 'classic' | 'improved', boolean][] = [
        ...STAGES.map((_, i): [string, Stage[], 'classic', boolean] => [`the first ${i + 1} stages`, STAGES.slice(0, i + 1), 'classic', false]),
        ...STAGES.map((stage): [string, Stage[], 'classic', boolean] => [`${stage} alone`, [stage], 'classic', false]),
        ['every stage, improved penumbra, cost view', [...STAGES], 'improved', true],
        ['the silhouette, cost view', [], 'classic', true],
    ];
    for (const [name, on, penumbra, costView] of combos) {
        for (const debug of [{}, { RAW_OUTPUT: true }, { RAW_OUTPUT: true, OCCLUSION_OUTPUT: true }, { COST_OUTPUT: true }] as Defines[]) {
            test(`glslangValidator accepts the pruned program: ${name} ${Object.keys(debug).join(' ') || ''}`, () => {
                const program = stageProgram(scene, on, { penumbra, costView });
                const source = composeShader(program.scene, { ...marchDefines(HERO.march), ...program.defines, ...debug }).source;
                assert.equal(validate(source), '');
            });
        }
    }
});
