// A driver's compile log for the reader's program, as issues the editor can mark: the reader's
// own line where the error is in their code, shaders/<file>:<line> where it is in the library,
// and each message put in words.
import { mapCompileLog } from '../glsl/log.ts';
import { shaderPath } from '../glsl/link.ts';
import { READER_FILE } from './program.ts';

export type ProgramIssue = {
    /** The line of the reader's code, or null when the error is elsewhere. */
    line: number | null;
    /** Where, for the reader: `line 3`, or `shaders/sdf/sdBox.glsl:4`. */
    where: string;
    message: string;
};

const LOCATED = /^(.+?):(\d+): (error|warning): (.*)$/;

/** The issues in a compile log; `files` is the composed shader's file list (ComposedShader.files). */
export function programIssues(log: string, files: string[]): ProgramIssue[] {
    const lines = mapCompileLog(log, files).split('\n').filter((line) => line !== '');
    const issues = lines.flatMap((text): ProgramIssue[] => {
        const located = LOCATED.exec(text);
        if (!located || located[3] !== 'error') return [];
        const [, file, lineNumber, , message] = located;
        const mine = file === shaderPath(READER_FILE);
        return [{ line: mine ? Number(lineNumber) : null, where: mine ? `line ${lineNumber}` : `${file}:${lineNumber}`, message: inWords(message) }];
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
    [/^'(\S+)' : {2}wrong operand types/, (op) => `${op} cannot combine these types: a float where a vector belongs, or the other way round?`],
    [/cannot convert from '([^']+)' to '([^']+)'/, (from, to) => `a ${glslType(from)} cannot be stored in a ${glslType(to)}`],
    [/^'return' : {2}type does not match/, () => 'the value returned is not of the type the function promises'],
    [/^'(\w+)' : {2}l-value required/, (name) => `${name} cannot be assigned to (a const or a uniform?)`],
    [/^'(\w+)' : {2}Missing entry point/, () => 'the shader has no main()'],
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

/** A glslang or ANGLE message as a sentence; one not in the table keeps its own words, quotes stripped. */
export function inWords(message: string): string {
    for (const [pattern, phrase] of PHRASES) {
        const match = pattern.exec(message);
        if (match) return phrase(...match.slice(1));
    }
    return message.replace(/\s+/g, ' ').replace(/^'([^']*)' : /, (_, token: string) => (token ? `${token}: ` : '')).trim();
}
