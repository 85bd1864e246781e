// The frame-time governor's control loop (lib/frame-governor.ts) against a model of a GPU whose
// frame time is a fixed cost plus a cost per pixel: it converges to the largest drawn step that fits
// the budget, holds that size through noisy and late-seen frame times, follows a cost that changes,
// stays inside its bounds whatever the frames cost, and draws the still frame at full resolution.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { FrameBudget, GOVERNOR, SCALE_STEPS, scaleStep } from '../../lib/frame-governor.ts';
import { seededRandom } from '../helpers/random.ts';

/** A frame that costs `fixedMs` plus `fullMs` at scale 1, the pixel part growing with scale². */
const frameTime = (scale: number, fullMs: number, fixedMs = 2) => fixedMs + fullMs * scale * scale;

/** The scale drawn is the largest step whose frame fits the budget (with its dead band), or the least scale. */
function assertLargestFitting(scale: number, fullMs: number): void {
    const index = SCALE_STEPS.indexOf(scale);
    assert.ok(index >= 0, `${scale} is not a step`);
    const ms = frameTime(scale, fullMs);
    assert.ok(ms <= GOVERNOR.budgetMs * (1 + GOVERNOR.deadband) || scale === GOVERNOR.minScale, `${ms} ms at scale ${scale}`);
    if (index > 0) assert.ok(frameTime(SCALE_STEPS[index - 1], fullMs) > GOVERNOR.budgetMs * (1 - GOVERNOR.deadband), `the step above, ${SCALE_STEPS[index - 1]}, would fit too`);
}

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
        test(`a ${fullMs} ms full-resolution frame converges to the largest step that fits ${GOVERNOR.budgetMs} ms`, () => {
            const budget = new FrameBudget();
            settle(budget, fullMs, 30);
            assertLargestFitting(budget.scale, fullMs);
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
        assertLargestFitting(budget.scale, 120);
    });

    test('frame times that wobble by ±25 % around the budget leave the size alone: the learnt scale moves inside its step', () => {
        const budget = new FrameBudget();
        settle(budget, 100, 30);
        const random = seededRandom(1);
        const wobble = () => random() * 2 - 1;
        let changes = 0;
        for (let i = 0; i < 300; i++) {
            const before = budget.scale;
            budget.measured(frameTime(before, 100) * (1 + 0.25 * wobble()), before);
            if (budget.scale !== before) changes++;
        }
        assert.ok(changes <= 6, `the drawn size changed ${changes} times in 300 frames`);
    });

    test('the drawn steps run from 1 down to the least scale, and a step holds until the learnt scale leaves its band by the hysteresis', () => {
        assert.equal(SCALE_STEPS[0], GOVERNOR.maxScale);
        assert.equal(SCALE_STEPS.at(-1), GOVERNOR.minScale);
        for (let i = 1; i < SCALE_STEPS.length; i++) assert.ok(SCALE_STEPS[i] < SCALE_STEPS[i - 1]);
        const [above, step, below] = SCALE_STEPS.slice(1, 4);
        assert.equal(scaleStep(step * (1 - GOVERNOR.hysteresis / 2), step), step);
        assert.equal(scaleStep(above * (1 + GOVERNOR.hysteresis / 2), step), step);
        assert.equal(scaleStep(step * (1 - 1.5 * GOVERNOR.hysteresis), step), below, 'past the lower edge: the step below');
        assert.equal(scaleStep(above * (1 + 1.5 * GOVERNOR.hysteresis), step), above, 'past the upper edge: the step at or below the learnt scale');
        assert.equal(scaleStep(0.5 * (above + step), 0.123), step, 'from a scale that is not a step: the step at or below');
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

    test('a 6 ms picture whose frames are mostly seen 20–100 ms late, as a fence behind the page\'s other GPU work is, keeps full resolution', () => {
        const budget = new FrameBudget();
        budget.move();
        const random = seededRandom(3);
        for (let i = 0; i < 60; i++) {
            const lateBy = i % GOVERNOR.window === 0 ? 2 * random() : 20 + 80 * random();
            budget.measured(frameTime(budget.scale, 6) + lateBy);
            assert.equal(budget.scale, 1, `frame ${i}`);
        }
    });

    test('a picture that turns costlier while it moves (a stage switched on in a drag) is followed down to the step that fits', () => {
        const budget = new FrameBudget();
        settle(budget, 20);
        assert.equal(budget.scale, 1);
        settle(budget, 150);
        assertLargestFitting(budget.scale, 150);
    });

    test('a picture drawn a step smaller goes back to full resolution once its frames are cheap again', () => {
        const budget = new FrameBudget();
        settle(budget, 40);
        assert.equal(budget.scale, SCALE_STEPS[1]);
        settle(budget, 10);
        assert.equal(budget.scale, 1);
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

describe('which frames the governor times', () => {
    /** Drives a moving budget for `frames` frames, timing those it asks for at `fullMs(frame)`; which were timed, and the scale after each. */
    function drive(budget: FrameBudget, frames: number, fullMs: (frame: number) => number) {
        const timed: boolean[] = [];
        const scales: number[] = [];
        budget.move();
        for (let i = 0; i < frames; i++) {
            const times = budget.timesFrame();
            timed.push(times);
            if (times) budget.measured(frameTime(budget.scale, fullMs(i)));
            scales.push(budget.scale);
        }
        return { timed, scales };
    }

    test(`a picture far within the budget is timed in its first ${GOVERNOR.window} moving frames, then one frame in ${GOVERNOR.sparseEvery}`, () => {
        const { timed } = drive(new FrameBudget(), 40, () => 6);
        timed.forEach((times, i) => assert.equal(times, i < GOVERNOR.window || (i - GOVERNOR.window + 1) % GOVERNOR.sparseEvery === 0, `frame ${i}`));
    });

    test('once a timed frame costs more than the share of the budget, every frame is timed again, and the scale follows the cost down', () => {
        const costlier = 24; // a stage switched on in a drag
        const { timed, scales } = drive(new FrameBudget(), 60, (i) => (i < costlier ? 6 : 150));
        const seen = timed.indexOf(true, costlier);
        assert.ok(seen - costlier < GOVERNOR.sparseEvery, `the new cost was first timed at frame ${seen}`);
        assert.ok(timed.slice(seen).every(Boolean), JSON.stringify(timed.slice(seen)));
        assertLargestFitting(scales[scales.length - 1], 150);
    });

    test('a picture drawn smaller than full size is timed in every frame, and still frames in none', () => {
        const budget = new FrameBudget();
        assert.equal(budget.timesFrame(), false, 'a still frame before any motion');
        const { timed, scales } = drive(budget, 40, () => 100);
        assert.ok(scales[scales.length - 1] < 1);
        assert.ok(timed.every(Boolean));
        budget.rest();
        assert.equal(budget.timesFrame(), false, 'the still frame after the motion');
    });
});
