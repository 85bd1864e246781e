// Every page loads on both software back ends with every widget ready, no console error or
// warning, and no request to any other origin.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Browser } from 'playwright-core';
import { BACKENDS, type Backend, type Site, openPage, rendererOf, waitForWidgets, closeSite, openSite } from '../helpers/browser.ts';
import { PAGES } from '../helpers/pages.ts';

for (const backend of Object.keys(BACKENDS) as Backend[]) {
    describe(`every page on ${backend}`, () => {
        let browser: Browser;
        let site: Site;
        before(async () => ({ browser, site } = await openSite(backend)));
        after(() => closeSite({ browser, site }));

        test(`the renderer is ${backend}`, async () => {
            const { page } = await openPage(browser, site.url);
            assert.match(await rendererOf(page), BACKENDS[backend].renderer);
            await page.close();
        });

        for (const path of PAGES) {
            test(`${path} loads with every widget ready and nothing on the console`, async () => {
                const { page, problems } = await openPage(browser, site.url + path);
                await waitForWidgets(page);
                const states = await page.locator('figure[data-widget]').evaluateAll((figures) =>
                    figures.map((f) => `${(f as HTMLElement).dataset.widget}: ${(f as HTMLElement).dataset.state}`));
                assert.deepEqual(states.filter((s) => !s.endsWith(': ready')), [], 'widgets not ready');
                assert.deepEqual(problems.console, []);
                assert.deepEqual(problems.foreignRequests, []);
                await page.close();
            });
        }
    });
}
