// The reader's brackets, matched before anything is compiled: a missing } is named where the reader
// sees it (the function it leaves open, on their last line) rather than at the library file the
// compiler reaches next, and the loop rewrite walks the matched pairs.
import type { LineIssue } from './sliders.ts';
import { type Token, glslTokens } from './tokens.ts';

/** The code's tokens (preprocessor lines left out) and, for each opening bracket's index, its closing one's. */
export type Bracketed = { tokens: Token[]; closing: Map<number, number> };

const PAIRS: Record<string, string> = { '(': ')', '[': ']', '{': '}' };
const CLOSERS = new Set(Object.values(PAIRS));

export function matchBrackets(source: string): { ok: true; code: Bracketed } | { ok: false; issue: LineIssue } {
    const all = glslTokens(source);
    const directive = directiveIssue(all);
    if (directive) return { ok: false, issue: directive };
    const tokens = all.filter((token) => !token.directive);
    const closing = new Map<number, number>();
    const open: number[] = [];
    for (let i = 0; i < tokens.length; i++) {
        const { text, line } = tokens[i];
        if (PAIRS[text]) {
            open.push(i);
        } else if (CLOSERS.has(text)) {
            const top = open.pop();
            if (top === undefined) return fail(line, `this ${text} closes nothing: one too many, or the ${opener(text)} it closes is missing`);
            const opened = tokens[top];
            if (PAIRS[opened.text] !== text) {
                return fail(opened.line, `this ${opened.text} is not closed: a ${PAIRS[opened.text]} is missing before the ${text} ${opened.line === line ? 'after it' : `on line ${line}`}`);
            }
            closing.set(top, i);
        }
    }
    if (open.length > 0) return fail(lastLine(source), unclosed(tokens, open[0]));
    return { ok: true, code: { tokens, closing } };
}

function fail(line: number, message: string): { ok: false; issue: LineIssue } {
    return { ok: false, issue: { line, message } };
}

const opener = (closer: string) => Object.keys(PAIRS).find((key) => PAIRS[key] === closer)!;

/** What the outermost bracket left open is: a function's body, a struct's, or a bracket. */
function unclosed(tokens: Token[], index: number): string {
    const { text, line } = tokens[index];
    const before = tokens[index - 1];
    if (text === '{' && before?.text === ')') {
        let depth = 0;
        for (let k = index - 1; k >= 0; k--) {
            depth += tokens[k].text === ')' ? 1 : tokens[k].text === '(' ? -1 : 0;
            if (depth === 0) {
                const name = tokens[k - 1];
                if (name?.kind === 'word') return `${name.text}() is not closed: a } is missing at its end, or inside it (its { is on line ${line})`;
                break;
            }
        }
    }
    if (text === '{' && before?.kind === 'word' && tokens[index - 2]?.text === 'struct') return `struct ${before.text} is not closed: a } is missing (its { is on line ${line})`;
    return `the ${text} on line ${line} is never closed: a ${PAIRS[text]} is missing`;
}

/** The last line with anything on it. */
function lastLine(source: string): number {
    const lines = source.split(/\r\n?|\n/);
    let last = lines.length;
    while (last > 1 && lines[last - 1].trim() === '') last--;
    return last;
}

/** A preprocessor line that opens a bracket it does not close would hide code's brackets from the rewrites. */
function directiveIssue(tokens: Token[]): LineIssue | null {
    const directives = tokens.filter((token) => token.directive);
    let open: string[] = [];
    for (let i = 0; i < directives.length; i++) {
        const { text, line } = directives[i];
        if (PAIRS[text]) open.push(text);
        else if (CLOSERS.has(text) && PAIRS[open.pop() ?? ''] !== text) open = ['unmatched'];
        const next = directives[i + 1];
        if (!next || next.text === '#') {
            if (open.length > 0) return { line, message: 'a # line must close the brackets it opens: the playground reads your brackets before any macro is expanded' };
            open = [];
        }
    }
    return null;
}
