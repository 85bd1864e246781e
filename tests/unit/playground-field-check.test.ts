// The field check's verdict: a field steeper than its declared L is flagged with a factor to divide
// by that covers it, a much gentler one is called timid, one that keeps its promise passes; a field
// that is discarded, not a number somewhere, constant, or around the camera is named for what it is
// and never told to declare a factor of 0; and the declared MAP_LIPSCHITZ is read from the reader's code.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { type FieldSamples, STEEP_MARGIN, TIMID_SHARE, declaredLipschitz, factorAbove, fieldVerdict } from '../../lib/playground/field-check.ts';

/** 1 600 rays that all hit, the camera outside, with this largest slope. */
const sloped = (most: number, more: Partial<FieldSamples> = {}): FieldSamples => ({ rays: 1600, written: 1600, hits: 1600, atEye: 3, most, broken: [], ...more });

describe('the field check’s verdict on a slope', () => {
    test('a field three times steeper than distance can tunnel, and the message says by how much', () => {
        const verdict = fieldVerdict(sloped(3.0004), 1);
        assert.equal(verdict.kind, 'steep');
        assert.match(verdict.message, /^max \|∇f\| = 3\.00 over the visible region: .*rays can tunnel.*Divide it by 3\.01, or write #define MAP_LIPSCHITZ 3\.01/);
    });

    test('an exact field passes, up to float32’s differences', () => {
        assert.equal(fieldVerdict(sloped(1), 1).kind, 'fine');
        assert.equal(fieldVerdict(sloped(1 + STEEP_MARGIN * 0.9), 1).kind, 'fine');
        assert.equal(fieldVerdict(sloped(1 + STEEP_MARGIN * 1.1), 1).kind, 'steep');
    });

    test('a field well under its L is a timid bound that costs steps, told a factor no smaller than its slope', () => {
        const verdict = fieldVerdict(sloped(0.3), 1);
        assert.equal(verdict.kind, 'timid');
        assert.match(verdict.message, /timid bound.*30 %.*MAP_LIPSCHITZ 0\.3 would/);
        assert.equal(fieldVerdict(sloped(TIMID_SHARE * 1.01), 1).kind, 'fine');
        assert.match(fieldVerdict(sloped(0.00123), 1).message, /MAP_LIPSCHITZ 0\.00123 would/);
    });

    test('the verdict is against the declared L', () => {
        assert.equal(fieldVerdict(sloped(3), 3).kind, 'fine');
        assert.equal(fieldVerdict(sloped(3), 2).kind, 'steep');
        assert.equal(fieldVerdict(sloped(1), 3).kind, 'timid');
        assert.match(fieldVerdict(sloped(3), 2).message, /your code declares MAP_LIPSCHITZ 2\.00/);
    });

    test('a view with no surface in it says so before the slope', () => {
        assert.match(fieldVerdict(sloped(1, { hits: 0 }), 1).message, /^no surface in view \(no ray meets one\), and max \|∇f\| = 1\.00/);
    });

    test('a suggested factor is rounded up, never down', () => {
        assert.deepEqual([3.0004, 0.3, 0.29991, 12.34, 1e-5, 2].map(factorAbove), ['3.01', '0.3', '0.3', '12.4', '1.0e-5', '2.0']);
    });
});

describe('a field that is no distance is named for what it is', () => {
    const noFactor = (message: string) => assert.doesNotMatch(message, /MAP_LIPSCHITZ [\d.]/);

    test('a flat field does not change, and has no surface', () => {
        const verdict = fieldVerdict(sloped(0, { hits: 0, atEye: 0.5 }), 1);
        assert.equal(verdict.kind, 'flat');
        assert.match(verdict.message, /does not change .*0\.50 at the camera.*no surface/);
        noFactor(verdict.message);
    });

    test('a camera inside the shape sees no surface', () => {
        const verdict = fieldVerdict(sloped(0, { atEye: -1e30 }), 1);
        assert.equal(verdict.kind, 'inside');
        assert.match(verdict.message, /no surface in view: the camera is inside the shape \(map\(\) is -1\.0e\+30 there\)/);
        noFactor(verdict.message);
    });

    test('a field that discards its pixels', () => {
        assert.match(fieldVerdict(sloped(0, { written: 0, hits: 0 }), 1).message, /discards every pixel/);
        const some = fieldVerdict(sloped(1, { written: 800 }), 1);
        assert.equal(some.kind, 'discarded');
        assert.match(some.message, /the pixels of 50 % of the rays/);
    });

    test('a field not a number over half of space says where', () => {
        const broken = [[0.4, 0.2, -0.8], [1.5, -0.3, 0.9], [0.1, 0.6, 0.2]] as [number, number, number][];
        const verdict = fieldVerdict(sloped(1, { broken }), 1);
        assert.equal(verdict.kind, 'not-a-number');
        assert.match(verdict.message, /not a number \(NaN\) or infinite on 1 % of the rays checked, at points such as \(0\.10, 0\.60, 0\.20\), and at every ray's first such point x > 0\./);
        assert.match(verdict.message, /Where it is finite, max \|∇f\| = 1\.00\.$/);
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
