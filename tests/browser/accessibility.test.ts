// Every page for every reader: labelled controls, a visible keyboard focus, text contrast at WCAG AA
// in the light and the dark theme, and layouts from phone to wide desktop that neither scroll sideways
// nor cut anything off at the side.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { reopen, waitForWidgets } from '../helpers/browser.ts';
import { describeWithSite } from '../helpers/suite.ts';
import { PAGES } from '../helpers/pages.ts';

/** Text elements whose contrast against their effective background falls below 4.5:1. */
function lowContrast(page: Page): Promise<string[]> {
    return page.evaluate(() => {
        const parse = (colour: string) => (colour.match(/[\d.]+/g) ?? []).map(Number);
        const luminance = ([r, g, b]: number[]) => {
            const channel = (c: number) => ((c /= 255) <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
            return 0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b);
        };
        const background = (node: Element | null): number[] => {
            for (; node; node = node.parentElement) {
                const rgba = parse(getComputedStyle(node).backgroundColor);
                if (rgba.length === 3 || rgba[3] > 0.5) return rgba.slice(0, 3);
            }
            return [255, 255, 255];
        };
        const failures: string[] = [];
        const selector = 'main p, main li, main a, main summary, main td, main th, figcaption, .knob-label, .readout, .wordmark, .site-header nav, .badge, .action-button, .code-summary-note';
        for (const node of document.querySelectorAll(selector)) {
            if (!(node as HTMLElement).offsetParent || !node.textContent?.trim()) continue;
            const text = luminance(parse(getComputedStyle(node).color));
            const behind = luminance(background(node));
            const ratio = (Math.max(text, behind) + 0.05) / (Math.min(text, behind) + 0.05);
            if (ratio < 4.5) failures.push(`${node.tagName.toLowerCase()}.${(node as HTMLElement).className}: ${ratio.toFixed(2)} "${node.textContent.trim().slice(0, 30)}"`);
        }
        return failures;
    });
}

/** Opens every go-deeper box and code panel, so what they hold is checked too. */
function openAsides(page: Page): Promise<void> {
    return page.locator('details').evaluateAll((all) => all.forEach((details) => ((details as HTMLDetailsElement).open = true)));
}

/**
 * Elements of the page that reach past the window's side, where the column clips them, unless a box
 * of theirs scrolls or clips on purpose (a table's, a formula's, the code editor's view).
 */
function pastTheEdge(page: Page): Promise<string[]> {
    return page.evaluate(() => {
        const inOwnBox = (node: Element) => {
            for (let box = node.parentElement; box; box = box.parentElement) if (getComputedStyle(box).overflowX !== 'visible') return true;
            return false;
        };
        return [...document.querySelectorAll('main *')].flatMap((node) => {
            const { left, right, width } = node.getBoundingClientRect();
            if (width === 0 || (left >= -0.5 && right <= innerWidth + 0.5) || inOwnBox(node)) return [];
            return [`${node.tagName.toLowerCase()}.${node.getAttribute('class') ?? ''} spans ${left.toFixed(0)}–${right.toFixed(0)} px: "${node.textContent?.trim().slice(0, 30)}"`];
        });
    });
}

/**
 * Formulas that do not wholly show: a display formula wider or taller than its
 * box (it would scroll), an inline one reaching past its paragraph (the column clips it). Those in a
 * table are left out: the table scrolls as a whole.
 */
function cutFormulas(page: Page): Promise<string[]> {
    return page.evaluate(() => {
        return [...document.querySelectorAll('main math')].flatMap((math) => {
            const name = `"${math.textContent?.slice(0, 30)}"`;
            if (math.classList.contains('tml-display')) {
                const scrolls = math.scrollWidth > math.clientWidth || math.scrollHeight > math.clientHeight;
                return scrolls ? [`display ${name}: ${math.scrollWidth} × ${math.scrollHeight} in ${math.clientWidth} × ${math.clientHeight}`] : [];
            }
            const block = math.closest('p, li, summary, figcaption');
            if (!block || math.closest('.table-wrap')) return [];
            const past = math.getBoundingClientRect().right - block.getBoundingClientRect().right;
            return past > 1 ? [`inline ${name}: ${past.toFixed(0)} px past its paragraph`] : [];
        });
    });
}

describeWithSite('accessibility on llvmpipe', 'llvmpipe', (session) => {
    for (const path of PAGES) {
        describe(path, () => {
            // One page per path, its tests in turn: loaded afresh at each width, as a reader's device
            // loads it, the widest last; the names and contrast are then read at that width. The dark
            // theme is CSS alone (prefers-color-scheme), so emulating it restyles the page as loading
            // it dark would.
            let page: Page;
            before(async () => {
                page = await session.browser.newPage({ colorScheme: 'light' });
            });
            after(() => page.close());

            test(`${path}: nothing cut off at the side from a 320 px phone to a 1600 px desktop, and no formula from 360 px`, async () => {
                for (const width of [320, 360, 768, 1600]) {
                    await page.setViewportSize({ width, height: 800 });
                    await reopen(page, session.site.url + path);
                    await waitForWidgets(page);
                    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
                    assert.ok(overflow <= 0, `${width} px: ${overflow} px too wide`);
                    await openAsides(page);
                    assert.deepEqual(await pastTheEdge(page), [], `${width} px`);
                    // Narrower than 360 px, the widest display formula scrolls in its own box.
                    if (width >= 360) assert.deepEqual(await cutFormulas(page), [], `${width} px`);
                }
            });

            test(`${path}: every control has an accessible name`, async () => {
                const unnamed = await page.locator('input, button, select, summary, [tabindex]').evaluateAll((nodes) =>
                    nodes.filter((node) => {
                        const input = node as HTMLInputElement;
                        const labelled = node.getAttribute('aria-label') || node.getAttribute('aria-labelledby') || input.labels?.length || node.textContent?.trim();
                        return !labelled;
                    }).map((node) => node.outerHTML.slice(0, 80)));
                assert.deepEqual(unnamed, []);
            });

            for (const colorScheme of ['light', 'dark'] as const) {
                test(`${path}: text contrast meets WCAG AA in the ${colorScheme} theme`, async () => {
                    await page.emulateMedia({ colorScheme });
                    await openAsides(page);
                    assert.deepEqual(await lowContrast(page), []);
                    const pageLuminance = await page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor);
                    assert.equal(Number(/rgb\((\d+)/.exec(pageLuminance)![1]) < 100, colorScheme === 'dark', `background ${pageLuminance}`);
                });
            }
        });
    }

    test('the keyboard focus is visible on links, sliders and buttons', async () => {
        const page = await session.browser.newPage();
        await page.goto(`${session.site.url}levels/3-march.html`);
        await waitForWidgets(page);
        const seen = new Set<string>();
        for (let i = 0; i < 40 && seen.size < 3; i++) {
            await page.keyboard.press('Tab');
            const focus = await page.evaluate(() => {
                const node = document.activeElement as HTMLElement;
                const style = getComputedStyle(node);
                return { kind: node.tagName === 'INPUT' ? 'slider' : node.tagName.toLowerCase(), outline: style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) >= 2 };
            });
            if (['a', 'slider', 'button'].includes(focus.kind)) {
                assert.ok(focus.outline, `no visible focus ring on a ${focus.kind}`);
                seen.add(focus.kind);
            }
        }
        assert.equal(seen.size, 3, `tabbed through only ${[...seen].join(', ')}`);
        await page.close();
    });
});
