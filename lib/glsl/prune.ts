// Prunes a linked shader to the features a widget has decided: the lines of every `#ifdef NAME`
// (or `#ifndef NAME`) block whose NAME is one of the decided names are kept or dropped here, with
// the directives, so the program and its code panel hold only the lines that run. Other
// preprocessor conditionals pass through untouched, for the driver. Segments keep their first
// line numbers (split where lines drop), so compile errors still map to shaders/<file>:<line>.
import type { LinkedShader, Segment } from './link.ts';

type Frame = { decided: boolean; taken: boolean; outerKeeps: boolean };

const CONDITIONAL = /^\s*#\s*(ifdef|ifndef)\s+(\w+)\s*$/;
const OPENING = /^\s*#\s*if/;
const ELSE = /^\s*#\s*else\b/;
const END = /^\s*#\s*endif\b/;
const DEFINE = /^\s*#\s*define\s+(\w+)\s*$/;

/**
 * `decided` names the switches the widget owns; `on` those of them switched on. A bare
 * `#define NAME` of a decided name in a kept line switches it on for the lines after it.
 */
export function pruneFeatures(linked: LinkedShader, decided: ReadonlySet<string>, on: ReadonlySet<string>): LinkedShader {
    const enabled = new Set(on);
    const stack: Frame[] = [];
    const keeping = () => stack.every((frame) => !frame.decided || frame.taken);
    const segments: Segment[] = [];
    for (const segment of linked.segments) {
        let current: Segment | undefined;
        segment.lines.forEach((line, index) => {
            if (!lineKept(line)) {
                current = undefined;
                return;
            }
            if (!current) {
                current = { path: segment.path, firstLine: segment.firstLine + index, lines: [] };
                segments.push(current);
            }
            current.lines.push(line);
        });
    }
    if (stack.length > 0) throw new Error('unbalanced #ifdef in a pruned shader');
    return { ...linked, segments };

    // Whether the line stays; decided directives never do.
    function lineKept(line: string): boolean {
        const conditional = CONDITIONAL.exec(line);
        if (conditional && decided.has(conditional[2])) {
            const outerKeeps = keeping();
            stack.push({ decided: true, taken: (conditional[1] === 'ifdef') === enabled.has(conditional[2]), outerKeeps });
            return false;
        }
        if (OPENING.test(line)) {
            stack.push({ decided: false, taken: true, outerKeeps: keeping() });
            return keeping();
        }
        const top = stack[stack.length - 1];
        if (ELSE.test(line) && top) {
            if (!top.decided) return keeping();
            top.taken = !top.taken;
            return false;
        }
        if (END.test(line) && top) {
            stack.pop();
            return !top.decided && top.outerKeeps;
        }
        const keep = keeping();
        const define = DEFINE.exec(line);
        if (keep && define && decided.has(define[1])) {
            enabled.add(define[1]);
            return false;
        }
        return keep;
    }
}
