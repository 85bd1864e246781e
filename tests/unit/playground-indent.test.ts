// Tab and Shift-Tab in the playground's editor as text edits, without a browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { indentLines } from '../../widgets/parts/indent.ts';

/** The text and selection after the edit. */
function apply(text: string, start: number, end: number, outdent: boolean) {
    const edit = indentLines(text, start, end, outdent);
    if (!edit) return null;
    return { text: text.slice(0, edit.from) + edit.text + text.slice(edit.to), start: edit.selectionStart, end: edit.selectionEnd };
}

test('Tab at a caret types spaces to the next stop of four', () => {
    assert.deepEqual(apply('ab', 2, 2, false), { text: 'ab  ', start: 4, end: 4 });
    assert.deepEqual(apply('x\nabcd', 6, 6, false), { text: 'x\nabcd    ', start: 10, end: 10 });
});

test('Tab over several lines indents each, blank lines left blank, and keeps them selected', () => {
    const text = 'float a;\n\nfloat b;\nfloat c;';
    const result = apply(text, 2, 12, false);
    assert.deepEqual(result, { text: '    float a;\n\n    float b;\nfloat c;', start: 6, end: 20 });
});

test('a selection ending at the start of a line leaves that line alone', () => {
    const result = apply('one\ntwo\nthree', 0, 8, false);
    assert.equal(result?.text, '    one\n    two\nthree');
});

test('Shift-Tab takes back up to four spaces or one tab from each line', () => {
    const result = apply('      a;\n  b;\n\tc;\nd;', 0, 19, true);
    assert.deepEqual(result?.text, '  a;\nb;\nc;\nd;');
    assert.deepEqual([result?.start, result?.end], [0, 12]);
    // At a caret on an indented line it takes the indent back from that line.
    assert.deepEqual(apply('x\n    y', 7, 7, true), { text: 'x\ny', start: 3, end: 3 });
    assert.equal(apply('no indent', 3, 3, true), null);
});
