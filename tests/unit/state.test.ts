import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { type Schema, decodeState, defaultState, encodeState, sanitizePatch } from '../../lib/state.ts';

const schema = {
    z: { kind: 'number', min: -1, max: 1, default: 0.3 },
    steps: { kind: 'number', min: 0, max: 512, default: 64, integer: true },
    cost: { kind: 'boolean', default: false },
    view: { kind: 'choice', options: ['sign', 'stripes'], default: 'sign' },
} satisfies Schema;

describe('widget state', () => {
    test('numbers are clamped to their range and integers rounded', () => {
        assert.deepEqual(sanitizePatch(schema, { z: 7, steps: 12.7 }), { z: 1, steps: 13 });
        assert.deepEqual(sanitizePatch(schema, { z: -1e308 }), { z: -1 });
    });

    test('unreadable values fall back to the default, unknown keys are dropped', () => {
        assert.deepEqual(sanitizePatch(schema, { z: Number.NaN, steps: 'lots', cost: 'maybe', view: '<img src=x>', extra: 1 }), { z: 0.3, steps: 64, cost: false, view: 'sign' });
    });

    test('a permalink round-trips the non-default fields', () => {
        const state = { ...defaultState(schema), z: -0.55, cost: true, view: 'stripes' as const };
        const text = encodeState(schema, state);
        assert.equal(text, 'z=-0.55&cost=1&view=stripes');
        assert.deepEqual({ ...defaultState(schema), ...decodeState(schema, text) }, state);
    });

    test('a permalink writes a hair from zero as zero and restores every other number exactly', () => {
        const state = { ...defaultState(schema), z: -1.99493e-17 };
        assert.equal(encodeState(schema, state), 'z=0');
        const precise = { ...defaultState(schema), z: 0.12345678901234567 };
        assert.equal(encodeState(schema, precise), 'z=0.12345678901234566');
        assert.equal(decodeState(schema, encodeState(schema, precise)).z, precise.z);
    });

    test('garbage, NaN, huge numbers and markup in a permalink give defaults or clamped values, never an error', () => {
        assert.deepEqual(decodeState(schema, 'z=NaN&steps=1e999&cost=<script>&view=%E0%A4%A'), { z: 0.3, steps: 64, cost: false, view: 'sign' });
        assert.deepEqual(decodeState(schema, 'z=1e300&steps=-5'), { z: 1, steps: 0 });
        assert.deepEqual(decodeState(schema, '&&==&z'), { z: 0.3 });
    });
});
