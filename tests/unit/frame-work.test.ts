// Work that waits for the frame drawing a change (widgets/parts/frame-work.ts): at once with no
// frame on its way; with one, after its draw, once per key with the latest work; never left
// waiting by a draw that throws.
import { beforeEach, test } from 'node:test';
import assert from 'node:assert/strict';
import { inDrawingFrame, requestDrawingFrame, runWaitingWork, workWaiting } from '../../widgets/parts/frame-work.ts';

let callbacks: (() => void)[] = [];
const animationFrame = () => {
    const now = callbacks;
    callbacks = [];
    for (const callback of now) callback();
};

beforeEach(() => {
    callbacks = [];
    globalThis.requestAnimationFrame = (callback: FrameRequestCallback) => callbacks.push(() => callback(0));
});

test('with no frame on its way, the work runs at once', () => {
    const ran: string[] = [];
    inDrawingFrame({}, () => ran.push('now'));
    assert.deepEqual(ran, ['now']);
    assert.equal(workWaiting(), false);
});

test('with a frame on its way, the work runs after that frame has drawn, and only its latest version', () => {
    const ran: string[] = [];
    const slice = {};
    requestDrawingFrame(() => ran.push('draw'));
    inDrawingFrame(slice, () => ran.push('first'));
    inDrawingFrame(slice, () => ran.push('latest'));
    inDrawingFrame({}, () => ran.push('other'));
    assert.equal(ran.length, 0);
    assert.equal(workWaiting(), true);
    animationFrame();
    assert.deepEqual([...ran], ['draw', 'latest', 'other']);
    inDrawingFrame(slice, () => ran.push('after'));
    assert.deepEqual(ran, ['draw', 'latest', 'other', 'after'], 'once the frame is drawn, work runs at once again');
});

test('a draw that throws still runs the waiting work, and later work is not held', () => {
    const ran: string[] = [];
    requestDrawingFrame(() => {
        throw new Error('lost');
    });
    inDrawingFrame({}, () => ran.push('waited'));
    assert.throws(animationFrame, /lost/);
    assert.deepEqual(ran, ['waited']);
    inDrawingFrame({}, () => ran.push('now'));
    assert.deepEqual(ran, ['waited', 'now']);
});

test('a still drawn outside the frames (Save PNG) runs the waiting work first', () => {
    const ran: string[] = [];
    requestDrawingFrame(() => {});
    inDrawingFrame({}, () => ran.push('probe'));
    runWaitingWork();
    assert.deepEqual(ran, ['probe']);
    animationFrame();
    assert.deepEqual(ran, ['probe']);
});
