// The loop rewrite: every for, while and do-while of the reader's code, nested or without braces,
// counts its passes in a block of its own and opens its body on the budget's check naming its line;
// comments and preprocessor lines are left alone, every line keeps its number, and a loop the rewrite
// cannot see (in a #define) is refused.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { boundLoops } from '../../lib/playground/loops.ts';

const rewrite = (source: string) => {
    const bounded = boundLoops(source, { spend: 'spend', passes: 'n' });
    assert.ok(bounded.ok, bounded.ok ? '' : bounded.issue.message);
    return bounded;
};
const check = (line: number) => `if (!spend(${line}, n++)) break;`;
const start = '{ int n = 0; ';

describe('every loop counts its passes and spends from the budget', () => {
    test('a for loop with braces opens its body on the check, inside the block of its counter', () => {
        const { source, lines } = rewrite('float d = 0.0;\nfor (int i = 0; i < 1; i += 0) { d += 1e-9; if (d > 1e30) break; }');
        assert.equal(source, `float d = 0.0;\n${start}for (int i = 0; i < 1; i += 0) { ${check(2)} d += 1e-9; if (d > 1e30) break; } }`);
        assert.deepEqual(lines, [2]);
    });

    test('for (;;), while (true) and a do-while', () => {
        assert.equal(rewrite('for(;;){x++;}').source, `${start}for(;;){ ${check(1)}x++;} }`);
        assert.equal(rewrite('while (true) {\n    x++;\n}').source, `${start}while (true) { ${check(1)}\n    x++;\n} }`);
        assert.equal(rewrite('do {\n    x++;\n} while (x > 0);').source, `${start}do { ${check(1)}\n    x++;\n} while (x > 0); }`);
    });

    test('a body without braces is given them, on the lines it is on', () => {
        assert.equal(rewrite('for (int i = 0; i < 4; i++)\n    x += 1.0;\ny = x;').source, `${start}for (int i = 0; i < 4; i++)\n    { ${check(1)} x += 1.0; } }\ny = x;`);
        assert.equal(rewrite('while (x < 1.0) x *= 2.0;').source, `${start}while (x < 1.0) { ${check(1)} x *= 2.0; } }`);
        assert.equal(rewrite('do x++; while (x < 4);').source, `${start}do { ${check(1)} x++; } while (x < 4); }`);
        assert.equal(rewrite('for (;;);').source, `${start}for (;;){ ${check(1)} ; } }`);
    });

    test('a body that is an if with an else, or a loop, is wrapped whole', () => {
        assert.equal(rewrite('for (;;) if (a) b(); else c();\nd();').source, `${start}for (;;) { ${check(1)} if (a) b(); else c(); } }\nd();`);
        assert.equal(
            rewrite('for (int i = 0; i < 3; i++)\n    for (int j = 0; j < 3; j++)\n        s += f(i, j);').source,
            `${start}for (int i = 0; i < 3; i++)\n    { ${check(1)} ${start}for (int j = 0; j < 3; j++)\n        { ${check(2)} s += f(i, j); } } } }`,
        );
    });

    test('nested loops each count and spend, each naming its line, and a do-while’s while opens no loop', () => {
        const { source, lines } = rewrite('for (;;) {\n    while (a) {\n        do { b(); } while (c);\n    }\n}');
        assert.equal(source, `${start}for (;;) { ${check(1)}\n    ${start}while (a) { ${check(2)}\n        ${start}do { ${check(3)} b(); } while (c); }\n    } }\n} }`);
        assert.deepEqual(lines, [1, 2, 3]);
    });

    test('comments and preprocessor lines are left alone, and every line keeps its number', () => {
        const source = [
            '// for (;;) { } in a comment',
            '/* while (true)',
            '   do { } while (true); */',
            '#define LOOPS 4 // for ever',
            'float map(vec3 p) {',
            '    for (int i = 0; i < LOOPS; i++) p = abs(p) - 0.5; // while',
            '    return length(p) - 0.2;',
            '}',
        ].join('\n');
        const { source: out, lines } = rewrite(source);
        const before = source.split('\n');
        const after = out.split('\n');
        assert.equal(after.length, before.length);
        after.forEach((line, i) => assert.equal(line, i === 5 ? `    ${start}for (int i = 0; i < LOOPS; i++) { ${check(6)} p = abs(p) - 0.5; } } // while` : before[i]));
        assert.deepEqual(lines, [6]);
    });

    test('words that hold a loop keyword are not loops', () => {
        const source = 'float format = 1.0; float whileAway = 2.0; float done = format + whileAway;';
        assert.deepEqual(rewrite(source), { ok: true, source, lines: [] });
    });
});

describe('what the rewrite refuses, with the line', () => {
    const refused = (source: string) => {
        const bounded = boundLoops(source, { spend: 'spend', passes: 'n' });
        assert.equal(bounded.ok, false);
        return bounded.ok ? { line: 0, message: '' } : bounded.issue;
    };

    test('a loop in a #define, which it cannot see', () => {
        const { line, message } = refused('float x;\n#define FOREVER for (;;)\nvoid f() { FOREVER { x++; } }');
        assert.equal(line, 2);
        assert.match(message, /loop cannot stand in a #define/);
        assert.equal(refused('#define again while\n').line, 1);
    });

    test('a loop without its header, a do without its while, a body without its ;', () => {
        assert.match(refused('void f() { for x++; }').message, /for needs its \( … \) right after it/);
        assert.match(refused('void f() {\n    do { x++; }\n}').message, /needs while \( … \); after it/);
        const noSemicolon = refused('void f() {\n    while (a)\n        x++\n}');
        assert.equal(noSemicolon.line, 3);
        assert.match(noSemicolon.message, /no ; at its end/);
    });
});
