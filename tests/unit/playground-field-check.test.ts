// The field check's verdict: a field steeper than its declared L is flagged with the factor to
// divide by, a much gentler one is called timid, one that keeps its promise passes, and the
// declared MAP_LIPSCHITZ is read from the reader's code.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { STEEP_MARGIN, TIMID_SHARE, declaredLipschitz, fieldVerdict } from '../../lib/playground/field-check.ts';

describe('the field check’s verdict', () => {
    test('a field three times steeper than distance can tunnel, and the message says by how much', () => {
        const verdict = fieldVerdict(3.0004, 1600, 1);
        assert.equal(verdict.kind, 'steep');
        assert.match(verdict.message, /^max \|∇f\| = 3\.00 over the visible region: .*rays can tunnel.*Divide it by 3\.00, or write #define MAP_LIPSCHITZ 3\.00/);
    });

    test('an exact field passes, up to float32’s differences', () => {
        assert.equal(fieldVerdict(1, 1600, 1).kind, 'fine');
        assert.equal(fieldVerdict(1 + STEEP_MARGIN * 0.9, 1600, 1).kind, 'fine');
        assert.equal(fieldVerdict(1 + STEEP_MARGIN * 1.1, 1600, 1).kind, 'steep');
    });

    test('a field well under its L is a timid bound that costs steps', () => {
        const verdict = fieldVerdict(0.3, 1600, 1);
        assert.equal(verdict.kind, 'timid');
        assert.match(verdict.message, /timid bound.*30 %/);
        assert.equal(fieldVerdict(TIMID_SHARE * 1.01, 1600, 1).kind, 'fine');
    });

    test('the verdict is against the declared L', () => {
        assert.equal(fieldVerdict(3, 1600, 3).kind, 'fine');
        assert.equal(fieldVerdict(3, 1600, 2).kind, 'steep');
        assert.equal(fieldVerdict(1, 1600, 3).kind, 'timid');
        assert.match(fieldVerdict(3, 1600, 2).message, /your code declares MAP_LIPSCHITZ 2\.00/);
    });

    test('no finite sample gives no verdict rather than a wrong one', () => {
        assert.equal(fieldVerdict(0, 0, 1).kind, 'unknown');
        assert.equal(fieldVerdict(Infinity, 10, 1).kind, 'unknown');
    });
});

describe('the declared MAP_LIPSCHITZ', () => {
    test('is read from a #define line, with or without brackets and a comment', () => {
        assert.equal(declaredLipschitz('#define MAP_LIPSCHITZ 3.0\nfloat map(vec3 p) { return 0.0; }'), 3);
        assert.equal(declaredLipschitz('  #  define MAP_LIPSCHITZ (2.5) // stretched\n'), 2.5);
        assert.equal(declaredLipschitz('#define MAP_LIPSCHITZ 1e1\n'), 10);
    });

    test('is 1 when the code declares none, or something that is not a positive number', () => {
        assert.equal(declaredLipschitz('float map(vec3 p) { return length(p) - 1.0; }'), 1);
        assert.equal(declaredLipschitz('// #define MAP_LIPSCHITZ 3.0 is in a comment\n'), 1);
        assert.equal(declaredLipschitz('#define MAP_LIPSCHITZ K\n'), 1);
        assert.equal(declaredLipschitz('#define MAP_LIPSCHITZ 0.0\n'), 1);
    });
});
