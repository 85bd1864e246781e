// The renderer's names kept out of the reader's way: in the playground's program every function,
// global and struct the library files declare (Level 4's renderer, the march, the budget of the
// reader's loops) takes the prefix lib_, so a helper of the reader's may be called shadow, light,
// fog or render. The palette's functions keep their names, as the reader calls them; the reader's
// code and the entry around it keep theirs (map, main, the uniforms the widget sets).
import type { LinkedShader } from '../glsl/link.ts';
import { type Token, applyEdits, glslTokens } from './tokens.ts';

export const LIBRARY_PREFIX = 'lib_';

/** A library name as the playground's program spells it. */
export const libraryName = (name: string) => `${LIBRARY_PREFIX}${name}`;

/**
 * The linked program with the names declared at the top of its library files (every file but the
 * reader's and the entry) prefixed wherever they occur outside the reader's code; names in `keep`
 * are left as they are.
 */
export function prefixLibraryNames(linked: LinkedShader, files: { reader: string; entry: string }, keep: ReadonlySet<string>): LinkedShader {
    const names = new Set<string>();
    for (const segment of linked.segments) {
        if (segment.path === files.reader || segment.path === files.entry) continue;
        for (const { text } of declaredNames(glslTokens(segment.lines.join('\n')))) if (!keep.has(text)) names.add(text);
    }
    const segments = linked.segments.map((segment) => {
        if (segment.path === files.reader) return segment;
        const text = segment.lines.join('\n');
        const tokens = glslTokens(text);
        const edits = tokens.filter((token, i) => token.kind === 'word' && names.has(token.text) && tokens[i - 1]?.text !== '.')
            .map((token) => ({ at: token.start, text: LIBRARY_PREFIX }));
        return { ...segment, lines: applyEdits(text, edits).split('\n') };
    });
    return { ...linked, segments };
}

/** Words that come before a name without typing it, and statements that declare nothing of the library's own. */
const NOT_TYPES = new Set(['return', 'else', 'uniform', 'precision', 'in', 'out', 'layout']);
const NOT_DECLARATIONS = new Set(['uniform', 'precision', 'layout']);

/** The functions, globals and structs a file declares at its top level (not its uniforms: the widget sets those by name). */
export function declaredNames(tokens: Token[]): Token[] {
    const names: Token[] = [];
    let braces = 0;
    let parens = 0;
    let statementStart = true;
    let skipped = false;
    for (let i = 0; i < tokens.length; i++) {
        const token = tokens[i];
        if (token.directive) continue;
        const { text } = token;
        if (statementStart) skipped = NOT_DECLARATIONS.has(text);
        statementStart = false;
        if (text === '{') braces++;
        else if (text === '}') braces--;
        else if (text === '(') parens++;
        else if (text === ')') parens--;
        if (braces === 0 && (text === ';' || text === '}')) statementStart = true;
        if (braces !== 0 || parens !== 0 || token.kind !== 'word' || skipped) continue;
        const before = tokens[i - 1];
        const after = tokens[i + 1]?.text;
        const typed = before !== undefined && !before.directive && before.kind === 'word' && !NOT_TYPES.has(before.text);
        if (before?.text === 'struct' || (typed && after === '(') || ((typed || before?.text === ',') && ['=', ';', ',', '['].includes(after ?? ''))) {
            names.push(token);
        }
    }
    return names;
}
