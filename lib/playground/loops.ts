// Every loop of the reader's code (for, while, do-while) made to end on any GPU: it counts its passes
// from where it starts, and its body opens by asking the budget (shaders/playground/loopBudget.glsl)
// for one more pass, breaking when it is refused: a loop may make LOOP_PASSES passes each time it
// starts, and the loops of one pixel LOOP_BUDGET in all. The rewrite is written on the lines that are
// there, so every line keeps its number and an error in the rewritten code is still on the reader's
// line; comments and preprocessor lines are left alone.
import type { LineIssue } from './sliders.ts';
import { type Bracketed, matchBrackets } from './brackets.ts';
import { type Token, applyEdits, glslTokens } from './tokens.ts';
import { LIBRARY_SOURCES } from './library.ts';

const budgetDefine = (name: string) => Number(new RegExp(`#define ${name} (\\d+)`).exec(LIBRARY_SOURCES['playground/loopBudget.glsl'])![1]);
/** The passes a loop may make each time it starts, and those every pixel's loops share, as loopBudget.glsl defines them. */
export const LOOP_PASSES = budgetDefine('LOOP_PASSES');
export const LOOP_BUDGET = budgetDefine('LOOP_BUDGET');

export type BoundLoops = { ok: true; source: string; lines: number[] } | { ok: false; issue: LineIssue };

/** The names the rewrite writes: the budget's function, and the counter each loop keeps of its passes. */
export type BudgetNames = { spend: string; passes: string };

const LOOP_WORDS = new Set(['for', 'while', 'do']);

/**
 * The source with every loop in a block that starts its counter, `{ int passes = 0; for (…) { if
 * (!spend(line, passes++)) break; … } }`; `lines` are the loops' lines.
 */
export function boundLoops(source: string, names: BudgetNames): BoundLoops {
    const hidden = loopInMacro(source);
    if (hidden) return { ok: false, issue: hidden };
    const matched = matchBrackets(source);
    if (!matched.ok) return matched;
    const { tokens } = matched.code;
    const edits: { at: number; text: string }[] = [];
    const lines: number[] = [];
    const doWhiles = new Set<number>(); // the index of each do-while's `while`, which opens no loop
    try {
        for (let i = 0; i < tokens.length; i++) {
            const { text, line } = tokens[i];
            if (!LOOP_WORDS.has(text) || doWhiles.has(i)) continue;
            let body = i + 1;
            if (text === 'do') doWhiles.add(statementEnd(matched.code, body));
            else body = afterGroup(matched.code, i + 1, text);
            const loopEnd = tokens[statementEnd(matched.code, i) - 1].end;
            edits.push({ at: tokens[i].start, text: `{ int ${names.passes} = 0; ` });
            const check = `if (!${names.spend}(${line}, ${names.passes}++)) break;`;
            if (tokens[body]?.text === '{') {
                edits.push({ at: tokens[body].end, text: ` ${check}` });
            } else {
                const end = statementEnd(matched.code, body);
                edits.push({ at: tokens[body].start, text: `{ ${check} ` }, { at: tokens[end - 1].end, text: ' }' });
            }
            edits.push({ at: loopEnd, text: ' }' });
            lines.push(line);
        }
    } catch (error) {
        if (error instanceof LoopShape) return { ok: false, issue: { line: error.line, message: error.message } };
        throw error;
    }
    return { ok: true, source: applyEdits(source, edits), lines };
}

/** The budget in words, for the editor's hint and the note. */
export const BUDGET_WORDS = `a loop of your code may make ${LOOP_PASSES.toLocaleString('en')} passes each time it starts, and your loops ${LOOP_BUDGET.toLocaleString('en')} in all for each pixel`;

/** What the figure says of the loops the budget cut short (their lines), or nothing when none was. */
export function cutLoopsNote(lines: readonly number[]): string {
    if (lines.length === 0) return '';
    const which = lines.length === 1 ? `The loop on line ${lines[0]} was` : `The loops on lines ${lines.slice(0, -1).join(', ')} and ${lines.at(-1)} were`;
    return `${which} cut short: ${BUDGET_WORDS}. A loop that never ends, or runs that long, stops there, and the picture shows the field as it was when it stopped.`;
}

class LoopShape extends Error {
    constructor(readonly line: number, message: string) {
        super(message);
    }
}

/** The index after the bracketed group that must open at `at` (a loop's or an if's header). */
function afterGroup({ tokens, closing }: Bracketed, at: number, keyword: string): number {
    const close = tokens[at]?.text === '(' ? closing.get(at) : undefined;
    if (close === undefined) throw new LoopShape(tokens[at - 1].line, `${keyword} needs its ( … ) right after it`);
    if (close + 1 >= tokens.length) throw new LoopShape(tokens[close].line, `this ${keyword} has no body after its ( … )`);
    return close + 1;
}

/** The index just after the statement that starts at `at`. */
function statementEnd(code: Bracketed, at: number): number {
    const { tokens, closing } = code;
    const first = tokens[at];
    if (!first) throw new LoopShape(tokens[at - 1]?.line ?? 1, 'a statement is missing here');
    switch (first.text) {
        case '{':
            return closing.get(at)! + 1;
        case 'if': {
            const then = statementEnd(code, afterGroup(code, at + 1, 'if'));
            return tokens[then]?.text === 'else' ? statementEnd(code, then + 1) : then;
        }
        case 'for':
        case 'while':
            return statementEnd(code, afterGroup(code, at + 1, first.text));
        case 'switch':
            return statementEnd(code, afterGroup(code, at + 1, 'switch'));
        case 'do': {
            const body = statementEnd(code, at + 1);
            if (tokens[body]?.text !== 'while') throw new LoopShape(first.line, 'this do { … } needs while ( … ); after it');
            const after = afterGroup(code, body + 1, 'while');
            if (tokens[after]?.text !== ';') throw new LoopShape(tokens[after - 1].line, 'a do-while ends with a ; after its while ( … )');
            return after + 1;
        }
        default:
            return simpleEnd(code, at, first);
    }
}

/** The end of an expression or declaration statement: its ; outside any bracket. */
function simpleEnd({ tokens, closing }: Bracketed, at: number, first: Token): number {
    for (let k = at; k < tokens.length; k++) {
        if (tokens[k].text === ';') return k + 1;
        if (tokens[k].text === '}') break;
        k = closing.get(k) ?? k;
    }
    throw new LoopShape(first.line, 'this statement has no ; at its end');
}

/** A loop keyword in a #define would make a loop the rewrite cannot see. */
function loopInMacro(source: string): LineIssue | null {
    const tokens = glslTokens(source);
    const hidden = tokens.find((token, i) => token.directive && LOOP_WORDS.has(token.text) && tokens[i - 1]?.text !== '#');
    return hidden ? { line: hidden.line, message: 'a loop cannot stand in a #define: the playground gives every loop a budget so that none runs for ever, and it sees loops only outside macros. Write the loop out where it runs' } : null;
}
