// Tab and Shift-Tab in the playground's editor, as one text edit: what to replace and where the
// selection goes after it. Pure, so it is tested without a browser.

export const INDENT = '    ';

export type IndentEdit = { from: number; to: number; text: string; selectionStart: number; selectionEnd: number };

/** The edit for Tab (or Shift-Tab when `outdent`) on text with this selection; null when nothing changes. */
export function indentLines(text: string, start: number, end: number, outdent: boolean): IndentEdit | null {
    // A caret (or a selection inside one line) takes Tab as typing: spaces up to the next stop.
    const lineStart = text.lastIndexOf('\n', start - 1) + 1;
    if (!outdent && !text.slice(start, end).includes('\n')) {
        const pad = INDENT.slice((start - lineStart) % INDENT.length);
        return { from: start, to: end, text: pad, selectionStart: start + pad.length, selectionEnd: start + pad.length };
    }
    // A selection that ends at the start of a line does not take that line with it.
    const lastEnd = end > start && text[end - 1] === '\n' ? end - 1 : end;
    const blockEnd = text.indexOf('\n', lastEnd) === -1 ? text.length : text.indexOf('\n', lastEnd);
    const lines = text.slice(lineStart, blockEnd).split('\n');
    const changed = lines.map((line) => (outdent ? line.replace(new RegExp(`^ {1,${INDENT.length}}|^\\t`), '') : line === '' ? line : INDENT + line));
    const replacement = changed.join('\n');
    if (replacement === text.slice(lineStart, blockEnd)) return null;
    const firstShift = changed[0].length - lines[0].length;
    return {
        from: lineStart, to: blockEnd, text: replacement,
        selectionStart: Math.max(lineStart, start + firstShift),
        selectionEnd: end + replacement.length - (blockEnd - lineStart),
    };
}
