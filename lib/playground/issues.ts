// A driver's compile log for the reader's program, as issues the editor can mark: the reader's
// own line where the error is in their code, shaders/<file>:<line> where it is in the library,
// and each message put in words.
import { mapCompileLog } from '../glsl/log.ts';
import { shaderPath } from '../glsl/link.ts';
import { READER_FILE } from './program.ts';
import { LIBRARY_PREFIX } from './names.ts';

export type ProgramIssue = {
    /** The line of the reader's code, or null when the error is elsewhere. */
    line: number | null;
    /** Where, for the reader: `line 3`, or `shaders/sdf/sdBox.glsl:4`. */
    where: string;
    message: string;
};

const LOCATED = /^(.+?):(\d+): (error|warning): (.*)$/;
/** The prefix the library's names take in the program (names.ts): a message names them as the reader knows them. */
const LIBRARY_NAME = new RegExp(`\\b${LIBRARY_PREFIX}`, 'g');

/** The issues in a compile log; `files` is the composed shader's file list (ComposedShader.files). */
export function programIssues(log: string, files: string[]): ProgramIssue[] {
    const lines = mapCompileLog(log, files).split('\n').filter((line) => line !== '');
    const issues = lines.flatMap((text): ProgramIssue[] => {
        const located = LOCATED.exec(text);
        if (!located || located[3] !== 'error') return [];
        const [, file, lineNumber, , message] = located;
        const mine = file === shaderPath(READER_FILE);
        return [{ line: mine ? Number(lineNumber) : null, where: mine ? `line ${lineNumber}` : `${file}:${lineNumber}`, message: inWords(message.replace(LIBRARY_NAME, '')) }];
    });
    // A log with nothing located is still worth showing whole.
    return issues.length > 0 || lines.length === 0 ? issues : [{ line: null, where: 'the shader', message: lines.join(' ') }];
}

const PHRASES: [RegExp, (...names: string[]) => string][] = [
    [/^'(\w+)' : undeclared identifier/, (name) => `${name} is not declared here: a typo, or something defined further down?`],
    [/^'(\w+)' : no matching overloaded function found/, (name) => `no form of ${name} takes these arguments: check their number and types`],
    [/^'(\w+)' : redefinition/, (name) => `${name} is defined twice`],
    [/^'(\w+)' : function already has a body/, (name) => `${name} is defined twice`],
    [/syntax error/, () => 'this line does not parse: a missing semicolon or bracket, here or just above?'],
    [/^'(\S+)' : +wrong operand types.*left-hand operand of type '([^']+)' and a right operand of type '([^']+)'/,
        (op, left, right) => `${op} cannot combine ${withArticle(glslType(left))} and ${withArticle(glslType(right))}${typeAdvice(left, right)}`],
    [/^'(\S+)' : +wrong operand types/, (op) => `${op} cannot combine these types: a float where a vector belongs, or the other way round?`],
    [/cannot convert from '([^']+)' to '([^']+)'/, (from, to) => `${withArticle(glslType(from))} cannot be stored in ${withArticle(glslType(to))}${typeAdvice(from, to)}`],
    [/^'return' : +(type does not match|function return is not matching type)/, () => 'the value returned is not of the type the function promises'],
    [/^'return' : +void function cannot return a value/, () => 'a void function returns nothing: write return; or give it a type'],
    [/^'(\w+)' : +function does not return a value/, (name) => `${name}() ends without returning a value: every path through it needs a return`],
    [/^'(\w+)' : +l-value required/, (name) => `${name} cannot be assigned to (a const or a uniform?)`],
    [/^'(\w+)' : +Missing entry point/, () => 'the shader has no main()'],
    [/not enough data provided for construction/, () => 'this vector or matrix is given too few components'],
    [/^'constructor' : +too many arguments/, () => 'this vector or matrix is given too many components'],
    [/^'(\w+)' : +(vector field selection out of range|vector swizzle selection out of range|illegal vector field selection)/, (fields) => `.${fields} asks for a component this vector does not have (a vec2 has x and y, a vec3 also z)`],
    [/^'(\w+)' : +boolean expression expected/, (word) => `${word} needs a condition that is true or false, such as d > 0.0`],
    [/^'(\w+)' : +dimension mismatch/, (op) => `${op}: the two sides are of different sizes`],
];

/** A driver's type description (` temp highp 3-component vector of float`) as its GLSL name (`vec3`). */
function glslType(description: string): string {
    const words = description.trim().replace(/\b(const|temp|uniform|in|out|inout|highp|mediump|lowp)\s+/g, '');
    const vector = /^(\d)-component vector of (float|int|uint|bool)$/.exec(words);
    if (vector) return `${{ float: '', int: 'i', uint: 'u', bool: 'b' }[vector[2]]}vec${vector[1]}`;
    const matrix = /^(\d)X(\d) matrix of float$/.exec(words);
    if (matrix) return matrix[1] === matrix[2] ? `mat${matrix[1]}` : `mat${matrix[1]}x${matrix[2]}`;
    return words;
}

const withArticle = (type: string) => `${/^(int|ivec)/.test(type) ? 'an' : 'a'} ${type}`;

/** A word on the commonest slip between two types: a whole number written where a float belongs. */
function typeAdvice(a: string, b: string): string {
    const types = [glslType(a), glslType(b)];
    return types.includes('int') && types.some((type) => /^(float|vec\d)$/.test(type)) ? ': write a float with its point, 1.0 rather than 1' : '';
}

/** A glslang or ANGLE message as a sentence; one not in the table keeps its own words, quotes stripped. */
export function inWords(message: string): string {
    for (const [pattern, phrase] of PHRASES) {
        const match = pattern.exec(message);
        if (match) return phrase(...match.slice(1));
    }
    return message.replace(/\s+/g, ' ').replace(/^'([^']*)' : /, (_, token: string) => (token ? `${token}: ` : '')).trim();
}
