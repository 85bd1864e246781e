import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { median, medianInterval } from '../../scripts/bench/stats.ts';
import { seededRandom } from '../helpers/random.ts';

/** `count` runs of `rounds` ratios around 1.05 with a spread like a frame ratio's, each run shifted by `runShift` times a draw of its own. */
function ratioRuns(count: number, rounds: number, runShift: number, seed: number): number[][] {
    const random = seededRandom(seed);
    return Array.from({ length: count }, () => {
        const shift = runShift * (random() - 0.5);
        return Array.from({ length: rounds }, () => 1.05 + shift + 0.3 * (random() - 0.5));
    });
}

const width = ({ low, high }: { low: number; high: number }) => high - low;

describe('the bench\'s interval of a median of ratios', () => {
    test('holds the median over every run, and is the same for the same runs', () => {
        const runs = ratioRuns(20, 6, 0.05, 1);
        const interval = medianInterval(runs);
        const all = median(runs.flat());
        assert.ok(interval.low <= all && all <= interval.high, `${interval.low}–${interval.high} should hold ${all}`);
        assert.deepEqual(medianInterval(runs), interval);
    });

    test('is a single value when every round reads the same', () => {
        assert.deepEqual(medianInterval(Array.from({ length: 20 }, () => Array(6).fill(1.08))), { low: 1.08, high: 1.08 });
    });

    test('narrows as runs are added', () => {
        const few = medianInterval(ratioRuns(20, 6, 0.05, 2));
        const many = medianInterval(ratioRuns(80, 6, 0.05, 2));
        assert.ok(width(many) < 0.75 * width(few), `80 runs ${width(many)} against 20 runs ${width(few)}`);
    });

    test('resamples whole runs: rounds that move together within a run widen it', () => {
        // The same values, once grouped by run (each run its own level) and once dealt across the runs.
        const grouped = ratioRuns(20, 6, 0.4, 3);
        const values = grouped.flat();
        const dealt = grouped.map((run, r) => run.map((_, i) => values[(i * grouped.length + r) % values.length]));
        assert.equal(median(dealt.flat()), median(values));
        assert.ok(width(medianInterval(grouped)) > 1.5 * width(medianInterval(dealt)), `grouped ${width(medianInterval(grouped))}, dealt ${width(medianInterval(dealt))}`);
    });
});
