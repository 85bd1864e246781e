// The benchmark's statistics: medians of frame times, and how well a median of round-by-round
// ratios is known, from a bootstrap over whole runs.
import { seededRandom } from '../../tests/helpers/random.ts';

export const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

/** The share of resampled medians an interval holds. */
export const INTERVAL_LEVEL = 0.9;
/** Resamplings of the runs behind an interval. */
export const RESAMPLES = 2000;
const RESAMPLE_SEED = 7;

export type Interval = { low: number; high: number };

/**
 * The INTERVAL_LEVEL interval of the median over every run's values, from medians of the runs drawn again with
 * replacement, whole runs at a time: a run's rounds were timed minutes apart from another run's and share what the
 * machine did meanwhile, so resampling single rounds would take them for more independent than they are. Seeded:
 * the same values give the same interval.
 */
export function medianInterval(runs: readonly (readonly number[])[]): Interval {
    const random = seededRandom(RESAMPLE_SEED);
    const medians: number[] = [];
    for (let i = 0; i < RESAMPLES; i++) {
        const drawn: number[] = [];
        for (let j = 0; j < runs.length; j++) drawn.push(...runs[Math.floor(random() * runs.length)]);
        medians.push(median(drawn));
    }
    medians.sort((a, b) => a - b);
    const tail = (1 - INTERVAL_LEVEL) / 2;
    return { low: medians[Math.floor(tail * (RESAMPLES - 1))], high: medians[Math.ceil((1 - tail) * (RESAMPLES - 1))] };
}
