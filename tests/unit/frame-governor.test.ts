// The frame-time governor's control loop (lib/frame-governor.ts) against a model of a GPU whose
// frame time is a fixed cost plus a cost per pixel: it converges to the budget, stays inside its
// bounds whatever the frames cost, and draws the still frame at full resolution.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { FrameBudget, GOVERNOR } from '../../lib/frame-governor.ts';

/** A frame that costs `fixedMs` plus `fullMs` at scale 1, the pixel part growing with scale². */
const frameTime = (scale: number, fullMs: number, fixedMs = 2) => fixedMs + fullMs * scale * scale;

function settle(budget: FrameBudget, fullMs: number, frames = 60): number[] {
    const scales: number[] = [];
    budget.move();
    for (let i = 0; i < frames; i++) {
        budget.measured(frameTime(budget.scale, fullMs));
        scales.push(budget.scale);
    }
    return scales;
}

describe('frame-time governor', () => {
    for (const fullMs of [60, 100, 150]) {
        test(`a ${fullMs} ms full-resolution frame converges to within the deadband of ${GOVERNOR.budgetMs} ms`, () => {
            const budget = new FrameBudget();
            settle(budget, fullMs, 30);
            const ms = frameTime(budget.scale, fullMs);
            assert.ok(Math.abs(GOVERNOR.budgetMs / ms - 1) <= GOVERNOR.deadband + 0.02, `${ms} ms at scale ${budget.scale}`);
        });
    }

    test('it never oscillates past the target once close: the scale changes monotonically from a cold start', () => {
        const scales = settle(new FrameBudget(), 120, 40);
        for (let i = 1; i < scales.length; i++) assert.ok(scales[i] <= scales[i - 1] + 1e-12, JSON.stringify(scales));
    });

    test('timed a frame late, as a GPU fence reports it, it still converges without hunting: each time is judged at the scale it was drawn at', () => {
        const budget = new FrameBudget();
        budget.move();
        const drawn: number[] = [];
        for (let i = 0; i < 40; i++) {
            drawn.push(budget.scale);
            if (i >= 1) budget.measured(frameTime(drawn[i - 1], 120), drawn[i - 1]);
        }
        for (let i = 1; i < drawn.length; i++) assert.ok(drawn[i] <= drawn[i - 1] + 1e-12, JSON.stringify(drawn));
        const ms = frameTime(budget.scale, 120);
        assert.ok(Math.abs(GOVERNOR.budgetMs / ms - 1) <= GOVERNOR.deadband + 0.02, `${ms} ms at scale ${budget.scale}`);
    });

    test('it stays inside [minScale, 1] for frames far too slow, far too fast, zero, negative or not a number', () => {
        const budget = new FrameBudget();
        budget.move();
        for (const ms of [1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6, 1e6]) budget.measured(ms);
        assert.equal(budget.scale, GOVERNOR.minScale);
        for (const ms of [0, -5, NaN, Infinity]) budget.measured(ms);
        assert.equal(budget.scale, GOVERNOR.minScale);
        for (let i = 0; i < 40; i++) budget.measured(0.1);
        assert.equal(budget.scale, GOVERNOR.maxScale);
    });

    test('a cheap scene is never scaled down', () => {
        assert.ok(settle(new FrameBudget(), 10).every((scale) => scale === 1));
    });

    test('at rest the scale is 1, still frames teach nothing, and the next motion starts from what was learnt', () => {
        const budget = new FrameBudget();
        settle(budget, 120);
        const learnt = budget.scale;
        assert.ok(learnt < 0.7, String(learnt));
        budget.rest();
        assert.equal(budget.scale, 1);
        budget.measured(500);
        assert.equal(budget.scale, 1);
        budget.move();
        assert.equal(budget.scale, learnt);
    });
});
