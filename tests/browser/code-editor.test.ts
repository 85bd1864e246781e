// The playground's editor in Chromium, on its own test page: highlighting as text nodes, line
// numbers, Tab and Shift-Tab with undo, insertAtCursor and replaceAll, issue markers wired for assistive
// technology, the change sent once typing stops, and a layout that fits a phone.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import type { PageProblems } from '../helpers/browser.ts';
import { type TestPage, openTestPage } from '../helpers/test-pages.ts';

describe('the playground’s editor', () => {
    let opened: TestPage;
    let page: Page;
    let problems: PageProblems;
    before(async () => {
        opened = await openTestPage('code-editor.html');
        ({ page, problems } = opened);
        await page.waitForFunction(() => window.editor !== undefined);
    });
    after(() => opened?.close());

    const textarea = () => page.locator('textarea.code-editor-input');
    const reset = (text: string) => page.evaluate((value) => {
        window.editor.value = value;
        window.changes = [];
    }, text);

    test('the textarea is labelled, described and draws the highlighted text as spans of text', async () => {
        assert.equal(await textarea().getAttribute('aria-label'), 'Your scene’s GLSL');
        const described = (await textarea().getAttribute('aria-describedby'))!.split(' ');
        for (const id of described) assert.equal(await page.locator(`#${id}`).count(), 1, id);
        assert.equal(await page.locator('.code-editor-highlight .tok-call', { hasText: 'sdSphere' }).count(), 1);
        const lines = (await textarea().inputValue()).split('\n').length;
        assert.equal(await page.locator('.code-editor-number').count(), lines);
        assert.equal(await page.locator('.code-editor-highlight').getAttribute('aria-hidden'), 'true');
    });

    test('markup typed into the editor stays text', async () => {
        await reset('float map(vec3 p) { return 0.0; }\n');
        await textarea().focus();
        await page.keyboard.press('Control+End');
        await page.keyboard.type('// <img src=x onerror=alert(1)><b>bold</b>');
        assert.equal(await page.locator('.code-editor img, .code-editor b').count(), 0);
        assert.match(await page.locator('.code-editor-highlight').innerText(), /<img src=x onerror=alert\(1\)><b>bold<\/b>/);
    });

    test('Tab indents the selected lines, Shift-Tab takes it back, and Ctrl-Z undoes each', async () => {
        const original = 'float map(vec3 p) {\nreturn sdSphere(p, 1.0);\n}\n';
        await reset(original);
        await textarea().focus();
        await textarea().evaluate((node: HTMLTextAreaElement) => node.setSelectionRange(0, 40));
        await page.keyboard.press('Tab');
        assert.equal(await textarea().inputValue(), '    float map(vec3 p) {\n    return sdSphere(p, 1.0);\n}\n');
        await page.keyboard.press('Shift+Tab');
        assert.equal(await textarea().inputValue(), original);
        await page.keyboard.press('Control+z');
        assert.equal(await textarea().inputValue(), '    float map(vec3 p) {\n    return sdSphere(p, 1.0);\n}\n');
        await page.keyboard.press('Control+z');
        assert.equal(await textarea().inputValue(), original);
        // Tab keeps focus in the editor until Esc; then it moves on.
        assert.ok(await textarea().evaluate((node) => node === document.activeElement));
        await page.keyboard.press('Escape');
        await page.keyboard.press('Tab');
        assert.ok(await textarea().evaluate((node) => node !== document.activeElement));
        assert.equal(await textarea().inputValue(), original);
    });

    test('insertAtCursor types at the caret, and undo takes it back', async () => {
        await reset('float map(vec3 p) {\n    return ;\n}\n');
        await textarea().evaluate((node: HTMLTextAreaElement) => node.setSelectionRange(31, 31));
        await page.evaluate(() => window.editor.insertAtCursor('sdBox(p, vec3(0.4))'));
        assert.equal(await textarea().inputValue(), 'float map(vec3 p) {\n    return sdBox(p, vec3(0.4));\n}\n');
        assert.equal(await page.locator('.code-editor-highlight .tok-call', { hasText: 'sdBox' }).count(), 1);
        await page.keyboard.press('Control+z');
        assert.equal(await textarea().inputValue(), 'float map(vec3 p) {\n    return ;\n}\n');
    });

    test('replaceAll is one edit that Ctrl-Z takes back, sends no change and leaves the focus where it was', async () => {
        const mine = 'float map(vec3 p) {\n    return sdTorus(p, 0.7, 0.2);\n}\n';
        await reset(mine);
        const outside = page.locator('#outside');
        await outside.focus();
        await page.evaluate(() => window.editor.replaceAll('float map(vec3 p) {\n    return sdBox(p, vec3(0.4));\n}\n'));
        assert.match(await textarea().inputValue(), /sdBox/);
        assert.equal(await page.locator('.code-editor-highlight .tok-call', { hasText: 'sdBox' }).count(), 1);
        assert.ok(await outside.evaluate((node) => node === document.activeElement));
        await textarea().focus();
        await page.keyboard.press('Control+z');
        assert.equal(await textarea().inputValue(), mine);
        await page.waitForTimeout(400);
        // The undo is the reader's own edit, which is sent; the replacement was not.
        assert.deepEqual(await page.evaluate(() => window.changes.map((change) => change.source)), [mine]);
    });

    test('one change is sent about 300 ms after typing stops, with the text', async () => {
        await reset('float map(vec3 p) { return length(p) - 1.0; }\n');
        await textarea().focus();
        await page.keyboard.press('Control+End');
        const lastInput = textarea().evaluate((node) => new Promise<number>((resolve) => {
            let last = 0;
            node.addEventListener('input', () => (last = performance.now()));
            setTimeout(() => resolve(last), 1200);
        }));
        await page.keyboard.type('// five', { delay: 60 });
        const typed = await lastInput;
        const changes = await page.evaluate(() => window.changes);
        assert.equal(changes.length, 1, JSON.stringify(changes));
        assert.ok(changes[0].source.endsWith('// five'));
        assert.ok(changes[0].at - typed >= 295 && changes[0].at - typed < 600, `${changes[0].at - typed} ms after the last key`);
    });

    test('issues mark their lines and are read out from a live region the textarea points to', async () => {
        await reset('float map(vec3 p) {\n    return sdSphere(p);\n}\n');
        await page.evaluate(() => window.editor.setIssues([
            { line: 2, where: 'line 2', message: 'no form of sdSphere takes these arguments' },
            { line: null, where: 'shaders/march/march.glsl:11', message: 'MARCH_HIT is defined twice' },
        ]));
        assert.deepEqual(await page.locator('.code-editor-number.has-issue').allInnerTexts(), ['2']);
        assert.equal(await page.locator('.code-editor-line.has-issue').count(), 1);
        assert.equal(await textarea().getAttribute('aria-invalid'), 'true');
        const list = page.locator('.code-editor-issues');
        assert.equal(await list.getAttribute('aria-live'), 'polite');
        assert.ok((await textarea().getAttribute('aria-describedby'))!.includes((await list.getAttribute('id'))!));
        assert.deepEqual(await page.locator('.code-editor-issue').allInnerTexts(), [
            'line 2 no form of sdSphere takes these arguments', 'shaders/march/march.glsl:11 MARCH_HIT is defined twice',
        ]);
        await page.evaluate(() => window.editor.setIssues([]));
        assert.equal(await page.locator('.code-editor-number.has-issue, .code-editor-issue').count(), 0);
        assert.equal(await textarea().getAttribute('aria-invalid'), 'false');
    });

    test('the highlighted layer and the numbers follow the textarea when it scrolls', async () => {
        await reset(Array.from({ length: 80 }, (_, i) => `float line${i} = ${i}.0; // ${'x'.repeat(120)}`).join('\n'));
        const where = () => page.evaluate(() => {
            const row = document.querySelectorAll('.code-editor-line')[25].getBoundingClientRect();
            const number = document.querySelectorAll('.code-editor-number')[25].getBoundingClientRect();
            const input = document.querySelector('textarea')!;
            return { top: row.top, left: row.left, number: number.top, scrollTop: input.scrollTop, scrollLeft: input.scrollLeft };
        });
        const before = await where();
        await textarea().evaluate((node) => node.scrollTo(200, 600));
        await page.waitForTimeout(100);
        const after = await where();
        assert.ok(after.scrollTop > 500 && after.scrollLeft > 150, JSON.stringify(after));
        assert.ok(Math.abs(before.top - after.top - after.scrollTop) <= 1, `moved ${before.top - after.top} px for ${after.scrollTop}`);
        assert.ok(Math.abs(before.left - after.left - after.scrollLeft) <= 1, `moved ${before.left - after.left} px for ${after.scrollLeft}`);
        assert.ok(Math.abs(before.number - after.number - after.scrollTop) <= 1);
    });

    test('the focus is visible and the editor fits a 390 px phone without sideways scrolling', async () => {
        await textarea().focus();
        const outline = await page.locator('.code-editor-area').evaluate((node) => getComputedStyle(node).outlineStyle);
        assert.notEqual(outline, 'none');
        await page.setViewportSize({ width: 390, height: 800 });
        await page.evaluate(() => {
            window.editor.value = 'uniform float radius; // slider 0.2 1.5 1.0\n\nfloat map(vec3 p) {\n    return sdSphere(p, radius) + 0.0 * sdBox(p, vec3(0.4, 0.3, 0.2));\n}\n';
            window.editor.setIssues([{ line: 4, where: 'line 4', message: 'no form of sdBox takes these arguments: check their number and types' }]);
        });
        const [pageWidth, editorRight, fontSize] = await page.evaluate(() => [
            document.documentElement.scrollWidth,
            document.querySelector('.code-editor')!.getBoundingClientRect().right,
            getComputedStyle(document.querySelector('textarea')!).fontSize,
        ]);
        assert.ok(pageWidth <= 390 && editorRight <= 390, `page ${pageWidth} px, editor to ${editorRight} px`);
        assert.equal(fontSize, '16px');
        await page.screenshot({ path: '/tmp/playground-editor-phone.png' });
        await page.setViewportSize({ width: 1100, height: 900 });
        await page.screenshot({ path: '/tmp/playground-editor-desktop.png' });
    });

    test('no console errors or foreign requests', () => {
        assert.deepEqual(problems, { console: [], foreignRequests: [] });
    });
});
