// JS heap bytes allocated per call of `work`, from V8's sampling heap profiler over the Chrome
// DevTools Protocol, counting objects the young and the old collector freed meanwhile too.
import type { Page } from 'playwright-core';

type ProfileNode = { selfSize: number; children: ProfileNode[] };
const total = (node: ProfileNode): number => node.selfSize + node.children.reduce((sum, child) => sum + total(child), 0);

export async function allocatedBytes(page: Page, work: () => Promise<unknown>, calls: number): Promise<number> {
    const session = await page.context().newCDPSession(page);
    try {
        await session.send('HeapProfiler.enable');
        await session.send('HeapProfiler.startSampling', { samplingInterval: 256, includeObjectsCollectedByMajorGC: true, includeObjectsCollectedByMinorGC: true });
        for (let i = 0; i < calls; i++) await work();
        const { profile } = await session.send('HeapProfiler.stopSampling');
        return total(profile.head as ProfileNode) / calls;
    } finally {
        await session.detach();
    }
}
