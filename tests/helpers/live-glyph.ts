// The live glyph under test: its page opened with only that figure waited for, and the built-in ring
// glyph put in place of the font's letter, whose rasterization differs from machine to machine.
import type { Page } from 'playwright-core';
import { type BrowserSite, type PageProblems, openPage } from './browser.ts';
import { maskFromField, ringGlyphField } from '../../lib/glyph/ring-glyph.ts';
import { LIVE_GLYPH } from '../../lib/scenes/live-glyph.ts';

export const RING_MASK = maskFromField(ringGlyphField, LIVE_GLYPH.maskResolution);

const FIGURE = 'figure[data-widget="live-glyph"]';

/** Level 5 with the live glyph scrolled into view and started; `consoleAtLoad` counts what the page logged while loading. */
export async function openLiveGlyph(session: BrowserSite, hash = ''): Promise<{ page: Page; problems: PageProblems; consoleAtLoad: number }> {
    const { page, problems } = await openPage(session.browser, `${session.site.url}levels/5-worlds.html${hash}`);
    const consoleAtLoad = problems.console.length;
    await page.locator(FIGURE).scrollIntoViewIfNeeded();
    await page.waitForFunction((sel) => document.querySelector<HTMLElement>(sel)!.dataset.state !== 'loading', FIGURE, { timeout: 20_000 });
    return { page, problems, consoleAtLoad };
}

/** Hands the ring glyph's mask to the widget (widgets/live-glyph.ts useMask). */
export async function useRingGlyph(page: Page): Promise<void> {
    await page.locator(FIGURE).evaluate((figure, bits) => {
        const widget = window.signedDistance.widgets.get(figure as HTMLElement)! as unknown as { useMask(mask: { width: number; height: number; data: Uint8Array }): void };
        const size = Math.sqrt(bits.length);
        widget.useMask({ width: size, height: size, data: Uint8Array.from(bits, (bit) => (bit === '1' ? 1 : 0)) });
    }, Array.from(RING_MASK.data).join(''));
}
