// A page of tests/pages/ in Chromium: the pages bundled into a folder of their own and served,
// a browser on llvmpipe, and the page opened with its console and requests watched.
import type { Browser, Page } from 'playwright-core';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { serve } from '../../scripts/static-server.mjs';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { bundleTestPages } from '../../scripts/test-pages.mjs';
import { type PageProblems, type Site, ROOT, launch, openPage } from './browser.ts';

export type TestPage = { browser: Browser; pages: Site; page: Page; problems: PageProblems; close(): Promise<void> };

export async function openTestPage(name: string): Promise<TestPage> {
    const [browser, pages] = await Promise.all([launch('llvmpipe'), bundleTestPages(ROOT).then((dir: string): Promise<Site> => serve(dir))]);
    const { page, problems } = await openPage(browser, `${pages.url}${name}`);
    return { browser, pages, page, problems, close: async () => {
        await browser.close();
        await pages.close();
    } };
}
