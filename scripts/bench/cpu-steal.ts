// The share of this machine's CPU time its host gave to other machines (the steal column of
// /proc/stat) over a span. On a shared virtual machine it slows and spreads every time the bench
// takes, as a load does, but no load average shows it.
import { readFileSync } from 'node:fs';

export type CpuTimes = { steal: number; total: number };

/** The CPU times since boot, summed over the cores; null where /proc/stat is missing. */
export function cpuTimes(): CpuTimes | null {
    try {
        // user nice system idle iowait irq softirq steal (the guest times after them are counted in user and nice)
        const ticks = readFileSync('/proc/stat', 'utf8').split('\n')[0].trim().split(/\s+/).slice(1, 9).map(Number);
        return { steal: ticks[7] ?? 0, total: ticks.reduce((sum, t) => sum + t, 0) };
    } catch {
        return null;
    }
}

/** The stolen share of the CPU time between two readings, or null without both. */
export function stealShare(from: CpuTimes | null, to: CpuTimes | null): number | null {
    if (!from || !to || to.total <= from.total) return null;
    return (to.steal - from.steal) / (to.total - from.total);
}
