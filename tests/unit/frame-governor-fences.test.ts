// The fence clock (lib/frame-governor.ts FenceClock) against a model of a GPU that runs frames one
// after another: each frame is charged its own work, not the wait behind earlier frames nor the
// wait for the next animation frame; fences seen together share their time; a gap in the chain
// is never charged to a frame; and, driving the governor, the scale settles where frames meet the budget.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { FENCES, FenceClock, FrameBudget, type FrameTime, GOVERNOR } from '../../lib/frame-governor.ts';

const FRAME_MS = 1000 / 60;
const POLL_MS = 4;

/**
 * Frames drawn at animation frames (at most two waiting, as a browser paces them), each costing
 * `cost(scale)` of GPU work once the one before it is done, their fences looked at every POLL_MS
 * except while `blind(t)` (the GPU's thread busy). Returns what the clock charged and when each frame was done.
 */
function run(frames: number, cost: (scale: number) => number, scale: () => number, feed: (t: FrameTime) => void = () => {}, blind = (_t: number) => false) {
    const done: number[] = [];
    const times: FrameTime[] = [];
    const clock = new FenceClock<number>();
    let drawAt = 0;
    let gpuFree = 0;
    let now = 0;
    for (let frame = 0; frame < frames; frame++) {
        if (frame >= 2) drawAt = Math.max(drawAt, Math.ceil(done[frame - 2] / FRAME_MS) * FRAME_MS);
        for (; now < drawAt; now += POLL_MS) if (!blind(now)) for (const t of clock.seen((id) => done[id] <= now, now)) (times.push(t), feed(t));
        const s = scale();
        gpuFree = Math.max(gpuFree, drawAt) + cost(s);
        done.push(gpuFree);
        clock.drawn(frame, drawAt, s);
        drawAt += FRAME_MS;
    }
    return { times, done };
}

const close = (actual: number, expected: number, slack: number, what: string) => assert.ok(Math.abs(actual - expected) <= slack, `${what}: ${actual} against ${expected}`);

describe('fence clock', () => {
    for (const ms of [6, 12, 40, 90]) {
        test(`a ${ms} ms frame is charged about ${ms} ms, whether the GPU keeps up with the animation frames or frames queue behind each other`, () => {
            const { times } = run(60, () => ms, () => 1);
            assert.ok(times.length >= 55, `${times.length} frames timed`);
            for (const t of times.slice(2)) close(t.ms, ms, POLL_MS, 'charged');
        });
    }

    test('fences seen together share the time the GPU spent on them, and together are charged what it was busy', () => {
        const blind = (t: number) => t % 200 < 120; // the page can look only 80 ms in every 200
        const { times, done } = run(60, () => 25, () => 1, () => {}, blind);
        const busy = done[done.length - 1] - 0;
        const charged = times.reduce((sum, t) => sum + t.ms, 0);
        assert.ok(charged <= busy + POLL_MS && charged >= 0.8 * busy, `${charged} ms charged for ${busy} ms of work`);
        const mean = charged / times.length;
        close(mean, 25, 2, 'mean');
    });

    test('each fence is released once, and only once it signalled or the clock gave it up', () => {
        const released: number[] = [];
        const clock = new FenceClock<number>((fence) => released.push(fence));
        clock.drawn(0, 0, 1);
        clock.drawn(1, 10, 1);
        assert.deepEqual(clock.seen((fence) => fence === 0, 20), [{ ms: 20, scale: 1 }]);
        assert.deepEqual(released, [0]);
        assert.deepEqual(clock.seen(() => false, 30), []);
        assert.deepEqual(clock.seen(() => false, 10 + FENCES.giveUpMs + 1), []);
        assert.deepEqual(released, [0, 1]);
        assert.equal(clock.waiting, 0);
    });

    test('frames that went unseen (pushed out, or given up) are charged to no frame: the next signal only restarts the chain', () => {
        const clock = new FenceClock<number>();
        for (let i = 0; i <= FENCES.maxPending; i++) clock.drawn(i, i, 1);
        assert.equal(clock.waiting, FENCES.maxPending);
        assert.deepEqual(clock.seen(() => true, 500), []);
        clock.drawn(100, 510, 0.5);
        assert.deepEqual(clock.seen(() => true, 530), [{ ms: 20, scale: 0.5 }]);
        clock.drawn(101, 540, 0.5);
        clock.seen(() => false, 540 + FENCES.giveUpMs + 1);
        clock.drawn(102, 3000, 0.5);
        assert.deepEqual(clock.seen(() => true, 3010), []);
    });

    test('a lost context\'s fences are forgotten without being released', () => {
        const released: number[] = [];
        const clock = new FenceClock<number>((fence) => released.push(fence));
        clock.drawn(0, 0, 1);
        clock.clear();
        assert.equal(clock.waiting, 0);
        assert.deepEqual(released, []);
    });

    for (const fullMs of [60, 100, 150]) {
        test(`driving the governor, a ${fullMs} ms full-resolution frame settles within the deadband of ${GOVERNOR.budgetMs} ms, not at the least scale`, () => {
            const budget = new FrameBudget();
            budget.move();
            const cost = (scale: number) => 2 + fullMs * scale * scale;
            run(120, cost, () => budget.scale, (t) => budget.measured(t.ms, t.scale));
            assert.ok(budget.scale > GOVERNOR.minScale, String(budget.scale));
            assert.ok(Math.abs(GOVERNOR.budgetMs / cost(budget.scale) - 1) <= GOVERNOR.deadband + 0.05, `${cost(budget.scale)} ms at scale ${budget.scale}`);
        });
    }
});
