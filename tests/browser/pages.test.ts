// Every page loads on both software back ends with every widget ready, no console error or
// warning, and no request to any other origin.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { BACKENDS, type Backend, openPage, rendererOf, waitForWidgets } from '../helpers/browser.ts';
import { describeWithSite } from '../helpers/suite.ts';
import { PAGES } from '../helpers/pages.ts';

for (const backend of Object.keys(BACKENDS) as Backend[]) {
    describeWithSite(`every page on ${backend}`, backend, (session) => {
        test(`the renderer is ${backend}`, async () => {
            const { page } = await openPage(session.browser, session.site.url);
            assert.match(await rendererOf(page), BACKENDS[backend].renderer);
            await page.close();
        });

        for (const path of PAGES) {
            test(`${path} loads with every widget ready and nothing on the console`, async () => {
                const { page, problems } = await openPage(session.browser, session.site.url + path);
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
