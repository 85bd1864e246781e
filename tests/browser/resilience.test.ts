// What a browser can do to a page: lose every widget's context and give it back (same pixels
// after), hold many widgets on one page (never more than 8 live contexts), and leave the page idle
// (nothing draws).
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { type PageProblems, waitForWidgets, watchPage } from '../helpers/browser.ts';
import { describeWithSite } from '../helpers/suite.ts';
import { DIST, PAGES, widgetsOn } from '../helpers/pages.ts';
import { renderWidget } from '../helpers/widgets.ts';
import { countDrawCalls, drawCallsDuring, loseAndRestore } from '../helpers/context-loss.ts';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { serve } from '../../scripts/static-server.mjs';

describeWithSite('resilience on llvmpipe', 'llvmpipe', (session) => {
    for (const path of PAGES) {
        describe(path, () => {
            // One page per path, held still from its load (reduced motion) and counting its draws:
            // it is first left idle, then each of its widgets loses its context.
            let page: Page, problems: PageProblems;
            before(async () => {
                page = await session.browser.newPage({ viewport: { width: 1100, height: 900 }, reducedMotion: 'reduce' });
                problems = watchPage(page, session.site.url);
                await page.addInitScript(countDrawCalls);
                await page.goto(session.site.url + path);
                await waitForWidgets(page);
            });
            after(() => page.close());

            test(`${path}: nothing draws while the page is idle (reduced motion)`, async () => {
                await page.waitForTimeout(300);
                const draws = await drawCallsDuring(page, 1000);
                assert.equal(draws, 0, `${draws} draws in an idle second`);
            });

            if (widgetsOn(path).length === 0) return;
            test(`${path}: every widget recovers from a lost context with the same pixels`, async () => {
                const names = widgetsOn(path);
                for (const [index, name] of names.entries()) {
                    const ofItsKind = names.slice(0, index).filter((other) => other === name).length;
                    await page.locator('figure[data-widget]').nth(index).scrollIntoViewIfNeeded();
                    const before = await renderWidget(page, name, 96, 64, ofItsKind);
                    await loseAndRestore(page, 'figure[data-widget]', index);
                    const afterLoss = await renderWidget(page, name, 96, 64, ofItsKind);
                    assert.deepEqual(afterLoss.data, before.data, `${name}: pixels differ after the context came back`);
                }
                assert.deepEqual(problems.console, []);
            });
        });
    }

    test('a page with twelve widgets never holds more than 8 live contexts, and each draws when reached', async () => {
        const folder = mkdtempSync(join(tmpdir(), 'many-widgets-'));
        cpSync(DIST, folder, { recursive: true });
        const level = readFileSync(join(DIST, 'levels/3-march.html'), 'utf8');
        const figure = /<figure class="widget" data-widget="field-slicer"[\s\S]*?<\/figure>/.exec(level)![0];
        const filler = '<p>Filler text that keeps the figures apart, so only a few are on screen at once.</p>'.repeat(6);
        writeFileSync(join(folder, 'levels/many.html'), level.replace(/<main>[\s\S]*<\/main>/, `<main>${Array(12).fill(figure + filler).join('')}</main>`));
        const manySite = await serve(folder);
        const page = await session.browser.newPage({ viewport: { width: 900, height: 700 } });
        const errors: string[] = [];
        page.on('console', (message) => message.type() === 'error' && errors.push(message.text()));
        // Count the contexts the page itself creates, without creating any.
        await page.addInitScript(() => {
            const created: WebGL2RenderingContext[] = [];
            Object.assign(window, { createdContexts: created });
            const original = HTMLCanvasElement.prototype.getContext;
            HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...args: Parameters<typeof original>) {
                const context = original.apply(this, args);
                if (args[0] === 'webgl2' && context && !created.includes(context as WebGL2RenderingContext)) created.push(context as WebGL2RenderingContext);
                return context;
            } as typeof original;
        });
        await page.goto(`${manySite.url}levels/many.html`);
        let most = 0;
        const figures = page.locator('figure[data-widget]');
        for (let i = 0; i < 12; i++) {
            await figures.nth(i).scrollIntoViewIfNeeded();
            await page.waitForFunction((i) => document.querySelectorAll<HTMLElement>('figure[data-widget]')[i].dataset.state === 'ready', i);
            const live = await page.evaluate(() => (window as unknown as { createdContexts: WebGL2RenderingContext[] }).createdContexts.filter((gl) => !gl.isContextLost()).length);
            most = Math.max(most, live);
        }
        assert.ok(most <= 8, `${most} live contexts`);
        await figures.nth(0).scrollIntoViewIfNeeded();
        await page.waitForFunction(() => document.querySelector<HTMLElement>('figure[data-widget]')!.dataset.state === 'ready');
        assert.ok(most >= 6, `only ${most} contexts were ever live at once`);
        assert.deepEqual(errors, []);
        await page.close();
        await manySite.close();
    });
});
