// Every page checked by a standard engine, axe-core, against WCAG 2.0 and 2.1 levels A and AA, in the
// light and the dark theme, with every widget ready and every code panel and go-deeper box open.
import { before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { waitForWidgets } from '../helpers/browser.ts';
import { PAGES } from '../helpers/pages.ts';
import { ROOT } from '../helpers/root.ts';
import { describeWithSite } from '../helpers/suite.ts';

const AXE = readFileSync(join(ROOT, 'node_modules/axe-core/axe.min.js'), 'utf8');
const WCAG_A_AA = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

type AxeResults = { violations: { id: string; impact: string; nodes: { target: string[] }[] }[] };

/** One line per rule axe finds broken: its id, its impact and the elements it names. */
async function axeViolations(page: Page): Promise<string[]> {
    // The page's CSP forbids inline script, so the context that runs this bypasses it (see below).
    await page.addScriptTag({ content: AXE });
    const results = await page.evaluate((tags) => (window as unknown as { axe: { run(c: Document, o: object): Promise<AxeResults> } })
        .axe.run(document, { runOnly: { type: 'tag', values: tags } }), WCAG_A_AA);
    return results.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

describeWithSite('axe-core, WCAG 2.1 A and AA', 'llvmpipe', (session) => {
    let page: Page;
    before(async () => {
        // Only this test's context bypasses the CSP, to inject axe; tests/unit/site checks the CSP itself.
        const context = await session.browser.newContext({ colorScheme: 'light', bypassCSP: true, viewport: { width: 1100, height: 900 } });
        page = await context.newPage();
    });

    for (const path of PAGES) {
        describe(path, () => {
            before(async () => {
                await page.goto(session.site.url + path);
                await waitForWidgets(page);
                await page.locator('details').evaluateAll((all) => all.forEach((d) => ((d as HTMLDetailsElement).open = true)));
                await page.waitForFunction(() => [...document.querySelectorAll('details.code-panel')].every((d) => d.querySelector('.code-file')));
            });

            // The dark theme is CSS alone (prefers-color-scheme): emulating it restyles the page as loading it dark would.
            for (const colorScheme of ['light', 'dark'] as const) {
                test(`${path}: no violations in the ${colorScheme} theme`, async () => {
                    await page.emulateMedia({ colorScheme });
                    assert.deepEqual(await axeViolations(page), []);
                });
            }
        });
    }
});
