// GLSL as tokens for the playground's rewrites of a program (its loops given a budget, the
// library's names given a prefix): words, numbers and single punctuation characters with their
// offsets and lines; comments are skipped, and the tokens of a preprocessor line are marked.

export type Token = {
    kind: 'word' | 'number' | 'punct';
    text: string;
    /** Offsets of the token in the source: [start, end). */
    start: number;
    end: number;
    /** The 1-based line the token is on. */
    line: number;
    /** Whether the token is on a preprocessor line (`#define …`, with its continuations). */
    directive: boolean;
};

const WORD = /[A-Za-z_]\w*/y;
const NUMBER = /(?:0[xX][0-9a-fA-F]+|\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?[uUfF]?/y;

export function glslTokens(source: string): Token[] {
    const tokens: Token[] = [];
    let line = 1;
    let directive = false;
    let lineStart = true; // nothing but blanks since the last newline
    let i = 0;
    while (i < source.length) {
        const c = source[i];
        if (c === '\n') {
            // A backslash at the end of a preprocessor line continues it.
            if (!(directive && source[i - 1] === '\\')) directive = false;
            line++;
            lineStart = true;
            i++;
        } else if (c === ' ' || c === '\t' || c === '\r' || c === '\f' || c === '\v' || (c === '\\' && source[i + 1] === '\n')) {
            i++;
        } else if (source.startsWith('//', i)) {
            const end = source.indexOf('\n', i);
            i = end === -1 ? source.length : end;
        } else if (source.startsWith('/*', i)) {
            const end = source.indexOf('*/', i + 2);
            const stop = end === -1 ? source.length : end + 2;
            for (let k = i; k < stop; k++) if (source[k] === '\n') line++;
            i = stop;
        } else {
            if (c === '#' && lineStart) directive = true;
            lineStart = false;
            const kind = /[A-Za-z_]/.test(c) ? 'word' : /\d/.test(c) || (c === '.' && /\d/.test(source[i + 1] ?? '')) ? 'number' : 'punct';
            const pattern = kind === 'word' ? WORD : kind === 'number' ? NUMBER : null;
            let end = i + 1;
            if (pattern) {
                pattern.lastIndex = i;
                pattern.exec(source);
                end = pattern.lastIndex;
            }
            tokens.push({ kind, text: source.slice(i, end), start: i, end, line, directive });
            i = end;
        }
    }
    return tokens;
}

/** The code's tokens without its preprocessor lines. */
export function codeTokens(source: string): Token[] {
    return glslTokens(source).filter((token) => !token.directive);
}

/** The source with each of `edits` (an offset and the text put there) applied; edits at one offset keep their order. */
export function applyEdits(source: string, edits: { at: number; text: string }[]): string {
    const sorted = edits.map((edit, order) => ({ ...edit, order })).sort((a, b) => a.at - b.at || a.order - b.order);
    let out = '';
    let last = 0;
    for (const { at, text } of sorted) {
        out += source.slice(last, at) + text;
        last = at;
    }
    return out + source.slice(last);
}
