// The palette holds every primitive and operator of the library, with the facts its header and
// its twin's label state, and the library the playground links holds every file on disk.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { operatorLabels } from '../../lib/ops.ts';
import { LIBRARY_SOURCES } from '../../lib/playground/library.ts';
import { PALETTE } from '../../lib/playground/palette.ts';
import { primitiveLabels } from '../../lib/sdf.ts';
import { ROOT } from '../helpers/root.ts';

const filesIn = (dir: string) => readdirSync(join(ROOT, 'shaders', dir)).filter((f) => f.endsWith('.glsl')).map((f) => `${dir}/${f}`);

test('every shaders/sdf and shaders/ops file is in the palette, once', () => {
    assert.deepEqual(PALETTE.map((e) => e.file).sort(), [...filesIn('sdf'), ...filesIn('ops')].sort());
});

test('the playground’s library text is the file on disk', () => {
    for (const [path, text] of Object.entries(LIBRARY_SOURCES)) assert.equal(text, readFileSync(join(ROOT, 'shaders', path), 'utf8'), path);
    for (const file of [...filesIn('sdf'), ...filesIn('ops'), ...filesIn('light'), ...filesIn('camera'), ...filesIn('playground')]) {
        assert.ok(file in LIBRARY_SOURCES, `${file} is not in lib/playground/library.ts`);
    }
});

test('each entry carries its label, its header’s signature and level, and an insert calling it', () => {
    for (const entry of PALETTE) {
        const label = (entry.group === 'primitive' ? primitiveLabels : operatorLabels)[entry.name];
        assert.equal(entry.kind, label.kind, entry.name);
        if (label.kind !== 'not-a-bound') assert.equal(Number(entry.lipschitz), label.lipschitz, entry.name);
        assert.match(entry.signature, new RegExp(`^(float|vec2|vec3) ${entry.name}\\(`));
        assert.ok(LIBRARY_SOURCES[entry.file].includes(`${entry.signature.replace(/\s+/g, ' ')} {`), `${entry.name}: signature not in its file`);
        assert.ok(entry.level >= 1 && entry.level <= 5, `${entry.name}: level ${entry.level}`);
        assert.ok(entry.use.length > 10, `${entry.name}: use "${entry.use}"`);
        assert.match(entry.insert, new RegExp(`\\b${entry.name}\\(`));
    }
    const sphere = PALETTE.find((e) => e.name === 'sdSphere');
    assert.deepEqual([sphere?.kind, sphere?.lipschitz, sphere?.level, sphere?.dims, sphere?.insert], ['exact', '1', 3, 3, 'sdSphere(p, 0.5)']);
    assert.equal(PALETTE.find((e) => e.name === 'opWave')?.lipschitz, '(s + sqrt(s*s + 4)) / 2 with s = amplitude * frequency');
    assert.equal(PALETTE.find((e) => e.name === 'opUnion')?.dims, null);
});
