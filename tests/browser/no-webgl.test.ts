// With WebGL switched off (Chromium's --disable-webgl --disable-3d-apis) every lesson stays whole:
// each widget says so briefly and shows a still picture computed by the float64 twin.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Locator } from 'playwright-core';
import { openPage } from '../helpers/browser.ts';
import { describeWithSite } from '../helpers/suite.ts';
import { PAGES, widgetsOn } from '../helpers/pages.ts';

/** Colours among every seventh pixel of a 2D canvas: a blank or one-colour picture has one or two. */
function distinctColours(canvas: Locator): Promise<number> {
    return canvas.evaluate((node: HTMLCanvasElement) => {
        const context = node.getContext('2d');
        if (!context) return 0;
        const data = context.getImageData(0, 0, node.width, node.height).data;
        const colours = new Set<number>();
        for (let i = 0; i < data.length; i += 4 * 7) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
        return colours.size;
    });
}

describeWithSite('without WebGL2', 'no-webgl', (session) => {
    for (const path of PAGES) {
        test(`${path}: the text is whole and every widget shows a note and a still from the twin`, async () => {
            const { page, problems } = await openPage(session.browser, session.site.url + path);
            assert.ok((await page.locator('main p').count()) >= 2, 'the lesson text is missing');
            for (const [index, name] of widgetsOn(path).entries()) {
                const figure = page.locator('figure[data-widget]').nth(index);
                await figure.scrollIntoViewIfNeeded();
                await page.waitForFunction((i) => document.querySelectorAll<HTMLElement>('figure[data-widget]')[i].dataset.state !== 'loading', index);
                assert.equal(await figure.getAttribute('data-state'), 'no-webgl2', name);
                assert.match(await figure.locator('.stage-note').textContent() ?? '', /WebGL2/, `${name}: no note`);
                assert.ok((await distinctColours(figure.locator('canvas').first())) > 16, `${name}: the still picture is blank`);
                // A second picture beside the first (the look-at camera's outside view) is painted on a 2D canvas too.
                for (const beside of await figure.locator('canvas.outside-view').all()) assert.ok((await distinctColours(beside)) > 16, `${name}: the picture beside it is blank`);
            }
            assert.deepEqual(problems.console, []);
            await page.close();
        });
    }
});
