// The playground's editor, built on the platform: a textarea over a highlighted copy of its text,
// with line numbers, Tab and Shift-Tab indenting the selected lines (through the browser's own
// editing, so undo keeps working, as it does after the whole text is replaced), error markers on
// lines and a change event once typing stops.
import { element } from './figure.ts';
import { highlightLine } from './highlight.ts';
import { indentLines } from './indent.ts';

export type EditorIssue = { line: number | null; where: string; message: string };

export type CodeEditor = {
    root: HTMLElement;
    textarea: HTMLTextAreaElement;
    /** The text; setting it replaces the text outright (not as an undoable edit) and sends no change. */
    value: string;
    /** Types text at the caret (replacing the selection) as the reader would, undoable. */
    insertAtCursor(text: string): void;
    /** Replaces the whole text as one edit the reader can undo (Ctrl-Z brings the text before it back); sends no change. */
    replaceAll(text: string): void;
    /** Marks these issues' lines and lists them under the editor; an empty list clears them. */
    setIssues(issues: EditorIssue[]): void;
};

export type EditorOptions = {
    label: string;
    value: string;
    /** A line under the editor after the keys' hint: what the reader's text must or may hold. */
    hint?: string;
    /** Called with the text once typing has stopped for `quietMs`. */
    onChange(source: string): void;
    quietMs?: number;
};

let editors = 0;

export function mountCodeEditor(parent: HTMLElement, options: EditorOptions): CodeEditor {
    const id = `code-editor-${++editors}`;
    const root = element('div', 'code-editor');
    const gutter = element('div', 'code-editor-gutter');
    gutter.setAttribute('aria-hidden', 'true');
    const highlight = element('pre', 'code-editor-highlight');
    highlight.setAttribute('aria-hidden', 'true');
    const textarea = element('textarea', 'code-editor-input');
    Object.assign(textarea, { spellcheck: false, wrap: 'off', value: options.value, id: `${id}-input` });
    textarea.setAttribute('autocapitalize', 'off');
    textarea.setAttribute('autocomplete', 'off');
    textarea.setAttribute('aria-label', options.label);
    const hint = element('p', 'code-editor-hint', `Tab indents the selected lines, Shift-Tab takes the indent back; press Esc, then Tab, to leave the editor.${options.hint ? ` ${options.hint}` : ''}`);
    hint.id = `${id}-hint`;
    const issueList = element('ul', 'code-editor-issues');
    issueList.id = `${id}-issues`;
    issueList.setAttribute('aria-live', 'polite');
    textarea.setAttribute('aria-describedby', `${hint.id} ${issueList.id}`);
    // The highlighted copy scrolls inside a window of its own, so it never slides under the numbers.
    const view = element('div', 'code-editor-view');
    view.append(highlight);
    const area = element('div', 'code-editor-area');
    area.append(gutter, view, textarea);
    root.append(area, hint, issueList);
    parent.append(root);

    let issueLines = new Set<number>();
    const render = () => {
        const lines = textarea.value.split('\n');
        highlight.replaceChildren(...lines.map((line, i) => {
            const row = element('span', issueLines.has(i + 1) ? 'code-editor-line has-issue' : 'code-editor-line');
            row.append(...highlightLine(line), '\n');
            return row;
        }));
        gutter.replaceChildren(...lines.map((_, i) => element('span', issueLines.has(i + 1) ? 'code-editor-number has-issue' : 'code-editor-number', String(i + 1))));
        follow();
    };
    // The highlighted copy and the numbers move with the textarea, which does the scrolling.
    const follow = () => {
        highlight.style.transform = `translate(${-textarea.scrollLeft}px, ${-textarea.scrollTop}px)`;
        gutter.style.transform = `translateY(${-textarea.scrollTop}px)`;
    };

    let quiet: ReturnType<typeof setTimeout> | undefined;
    textarea.addEventListener('input', () => {
        render();
        clearTimeout(quiet);
        quiet = setTimeout(() => options.onChange(textarea.value), options.quietMs ?? 300);
    });
    textarea.addEventListener('scroll', follow);

    // Tab indents until Esc: then one Tab moves focus on, as it does everywhere else.
    let tabLeaves = false;
    textarea.addEventListener('keydown', (event) => {
        if (event.key === 'Escape') {
            tabLeaves = true;
            return;
        }
        if (event.key !== 'Tab' || event.ctrlKey || event.altKey || event.metaKey || tabLeaves) {
            tabLeaves = false;
            return;
        }
        event.preventDefault();
        const edit = indentLines(textarea.value, textarea.selectionStart, textarea.selectionEnd, event.shiftKey);
        if (!edit) return;
        textarea.setSelectionRange(edit.from, edit.to);
        typeText(textarea, edit.text);
        textarea.setSelectionRange(edit.selectionStart, edit.selectionEnd);
    });
    textarea.addEventListener('blur', () => (tabLeaves = false));

    render();
    return {
        root,
        textarea,
        get value() {
            return textarea.value;
        },
        set value(text: string) {
            textarea.value = text;
            render();
        },
        insertAtCursor(text) {
            textarea.focus();
            typeText(textarea, text);
        },
        replaceAll(text) {
            // The browser's editing keeps an undo step only for the focused field: focus comes back after.
            const focused = document.activeElement;
            textarea.focus({ preventScroll: true });
            textarea.select();
            typeText(textarea, text);
            clearTimeout(quiet);
            textarea.setSelectionRange(0, 0);
            textarea.scrollTop = 0;
            follow();
            if (focused === textarea) return;
            if (focused instanceof HTMLElement && focused !== document.body) focused.focus({ preventScroll: true });
            else textarea.blur();
        },
        setIssues(issues) {
            issueLines = new Set(issues.flatMap((issue) => (issue.line === null ? [] : [issue.line])));
            issueList.replaceChildren(...issues.map((issue) => {
                const item = element('li', 'code-editor-issue');
                item.append(element('span', 'code-editor-issue-where', issue.where), ` ${issue.message}`);
                return item;
            }));
            textarea.setAttribute('aria-invalid', String(issues.length > 0));
            render();
        },
    };
}

/** Replaces the selection with text through the browser's editing, so Ctrl-Z takes it back. */
function typeText(textarea: HTMLTextAreaElement, text: string): void {
    if (document.activeElement === textarea && document.execCommand('insertText', false, text)) return;
    // Without execCommand the edit still happens, at the cost of the undo history.
    textarea.setRangeText(text, textarea.selectionStart, textarea.selectionEnd, 'end');
    textarea.dispatchEvent(new Event('input'));
}
