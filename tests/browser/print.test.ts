// Levels on paper: under print media every figure shows an image of its picture (overlays
// included) with its knobs as text, no control shows, the go-deeper boxes open and the code panels
// close, and all of it comes back afterwards. Level 3's PDF is read back with poppler's tools:
// a sensible number of pages, every caption in its text, and a picture for every figure.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { type Site, closeSite, openPage, openSite, waitForWidgets } from '../helpers/browser.ts';
import { PAGES } from '../helpers/pages.ts';

type PrintedFigure = { name: string; stills: number; colours: number; knobs: string; controls: number; stageShown: boolean };

/** What print media shows of each figure: its still image, the image's colours, its knob line, whether the live stage still shows. */
function printedFigures(page: Page): Promise<PrintedFigure[]> {
    return page.evaluate(() => [...document.querySelectorAll<HTMLElement>('figure[data-widget]')].map((figure) => {
        const stills = figure.querySelectorAll<HTMLImageElement>('img.print-still');
        const still = stills[0];
        const seen = new Set<number>();
        if (still && still.naturalWidth > 0 && still.checkVisibility()) {
            const copy = Object.assign(document.createElement('canvas'), { width: still.naturalWidth, height: still.naturalHeight });
            const context = copy.getContext('2d')!;
            context.drawImage(still, 0, 0);
            const data = context.getImageData(0, 0, copy.width, copy.height).data;
            for (let i = 0; i < data.length; i += 4 * 3) seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
        }
        return {
            name: figure.dataset.widget ?? '',
            stills: stills.length,
            colours: seen.size,
            knobs: figure.querySelector('.print-knobs')?.textContent ?? '',
            controls: figure.querySelectorAll('.knobs input, .knobs select').length,
            stageShown: figure.querySelector<HTMLElement>('.stage')?.checkVisibility() ?? false,
        };
    }));
}

/** The page hears of print media at its next rendering update: waits until it has put its stills in and they have decoded. */
async function printMedia(page: Page): Promise<void> {
    await page.emulateMedia({ media: 'print' });
    await page.waitForFunction(() => {
        const stills = [...document.querySelectorAll<HTMLImageElement>('img.print-still')];
        return stills.length > 0 && stills.every((still) => still.complete);
    });
}

/** Controls that print media still displays (their own computed display is not none). */
function displayedControls(page: Page): Promise<string[]> {
    return page.evaluate(() => [...document.querySelectorAll('input, button, select, textarea')]
        .filter((control) => getComputedStyle(control).display !== 'none')
        .map((control) => control.outerHTML.slice(0, 80)));
}

function openBoxes(page: Page): Promise<{ deeperClosed: number; codeOpen: number }> {
    return page.evaluate(() => ({
        deeperClosed: document.querySelectorAll('details.deeper:not([open])').length,
        codeOpen: document.querySelectorAll('details.code-panel[open]').length,
    }));
}

describe('printing', () => {
    let browser: Browser;
    let site: Site;
    const folder = mkdtempSync(join(tmpdir(), 'signed-distance-print-'));
    before(async () => ({ browser, site } = await openSite('llvmpipe')));
    after(async () => {
        await closeSite({ browser, site });
        rmSync(folder, { recursive: true, force: true });
    });

    for (const path of PAGES) {
        test(`${path}: print media shows every figure as a picture with its knobs written out, and no controls`, async () => {
            const { page, problems } = await openPage(browser, site.url + path);
            await waitForWidgets(page);
            await page.locator('details.code-panel').first().evaluate((panel: HTMLDetailsElement) => (panel.open = true));
            const before = await openBoxes(page);
            await printMedia(page);
            for (const figure of await printedFigures(page)) {
                assert.equal(figure.stills, 1, `${figure.name}: stills`);
                // A blank picture is one colour; a silhouette (the renderer's first stage) is rightly two.
                assert.ok(figure.colours > 1, `${figure.name}: the printed picture is blank (${figure.colours} colours)`);
                assert.equal(figure.stageShown, false, `${figure.name}: the live stage still prints`);
                // A figure driven only by dragging (the Lipschitz probes) has no knobs to write out.
                if (figure.controls > 0) assert.match(figure.knobs, /^Set to: \S/, `${figure.name}: knobs not written out`);
                else assert.equal(figure.knobs, '', `${figure.name}: a knob line without knobs`);
            }
            assert.deepEqual(await displayedControls(page), []);
            assert.deepEqual(await openBoxes(page), { deeperClosed: 0, codeOpen: 0 });

            await page.emulateMedia({ media: 'screen' });
            await page.waitForFunction(() => document.querySelectorAll('img.print-still, .print-knobs').length === 0);
            assert.deepEqual(await openBoxes(page), before, 'the boxes were not put back');
            assert.deepEqual(problems.console, []);
            await page.close();
        });
    }

    test('Level 3: the stepper prints with its drawing layer; as a PDF, a sensible length with every caption and a picture per figure', async () => {
        const { page } = await openPage(browser, site.url + 'levels/3-march.html');
        await waitForWidgets(page);
        // Pixels where the printed still differs from the field canvas alone: the ray, its circles and handles.
        const differing = await page.evaluate(async () => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="sphere-stepper"]')!;
            const pixels = (source: CanvasImageSource, width: number, height: number) => {
                const context = Object.assign(document.createElement('canvas'), { width, height }).getContext('2d')!;
                context.drawImage(source, 0, 0, width, height);
                return context.getImageData(0, 0, width, height).data;
            };
            let field = new Uint8ClampedArray();
            window.signedDistance.widgets.get(figure)!.snapshot((canvas) => (field = pixels(canvas, 200, 100)));
            window.signedDistance.preparePrint();
            const still = figure.querySelector<HTMLImageElement>('img.print-still')!;
            await still.decode();
            const printed = pixels(still, 200, 100);
            window.signedDistance.finishPrint();
            let count = 0;
            for (let i = 0; i < field.length; i += 4) if (Math.abs(field[i] - printed[i]) + Math.abs(field[i + 1] - printed[i + 1]) > 48) count++;
            return count;
        });
        assert.ok(differing > 100, `only ${differing} of 20000 pixels show the drawing layer`);
        await page.evaluate(() => scrollTo(0, 0));
        const captions = await page.locator('figure[data-widget] figcaption strong').allTextContents();
        const pdf = join(folder, 'level3.pdf');
        await printMedia(page);
        await page.pdf({ path: pdf, format: 'A4' });
        await page.close();

        const pages = Number(/Pages:\s+(\d+)/.exec(execFileSync('pdfinfo', [pdf], { encoding: 'utf8' }))?.[1]);
        assert.ok(pages >= 5 && pages <= 25, `${pages} pages`);
        const text = execFileSync('pdftotext', ['-layout', pdf, '-'], { encoding: 'utf8' }).replace(/\s+/g, ' ');
        for (const caption of captions) assert.ok(text.includes(caption.replace(/\s+/g, ' ')), `caption missing from the PDF: ${caption}`);
        assert.match(text, /MAX_STEPS = \d+/, 'knob values missing from the PDF');
        assert.match(text, /\(1-distance\.html\)/, 'link targets missing from the PDF');
        assert.doesNotMatch(text, /Copy link|Save PNG|Shader source/, 'controls printed');
        const images = execFileSync('pdfimages', ['-list', pdf], { encoding: 'utf8' }).split('\n').slice(2).filter((line) => /\bimage\b/.test(line));
        assert.ok(images.length >= captions.length, `${images.length} pictures for ${captions.length} figures`);
    });
});

describe('printing without WebGL2', () => {
    let browser: Browser;
    let site: Site;
    before(async () => ({ browser, site } = await openSite('no-webgl')));
    after(() => closeSite({ browser, site }));

    test('Level 3 prints the twin-drawn stills', async () => {
        const { page, problems } = await openPage(browser, site.url + 'levels/3-march.html');
        // Mounted but never scrolled to: printing must draw the figures the reader has not reached.
        await page.waitForFunction(() => window.signedDistance.widgets.size === document.querySelectorAll('figure[data-widget]').length);
        await printMedia(page);
        for (const figure of await printedFigures(page)) {
            assert.equal(figure.stills, 1, figure.name);
            assert.ok(figure.colours > 16, `${figure.name}: the printed still is blank (${figure.colours} colours)`);
        }
        assert.deepEqual(problems.console, []);
        await page.close();
    });
});
