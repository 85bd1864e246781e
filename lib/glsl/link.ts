// The GLSL linker: splices a scene's `#include "…"` files once each, dependencies before their
// first user, so a program holds only the library code its entry reaches. Pure: no DOM, no fs.

/** Returns a file's text by its path under shaders/, or undefined when there is no such file. */
export type ReadShader = (path: string) => string | undefined;

/** A run of consecutive lines of one file, starting at 1-based line `firstLine`. */
export type Segment = { path: string; firstLine: number; lines: string[] };

export type LinkedShader = {
    entry: string;
    /** The entry's `#version` line; composition writes it first. */
    version: string;
    /** Every file spliced, in splice order (the entry first). */
    files: string[];
    segments: Segment[];
};

export class LinkError extends Error {
    override name = 'LinkError';
}

const INCLUDE = /^\s*#\s*include\s+"([^"]+)"\s*(\/\/.*)?$/;
const VERSION = /^\s*#\s*version\b/;

export function linkShader(entry: string, read: ReadShader): LinkedShader {
    const files: string[] = [];
    const segments: Segment[] = [];
    let version = '';

    const splice = (path: string, chain: string[], askedBy: string) => {
        if (chain.includes(path)) {
            throw new LinkError(`include cycle: ${[...chain.slice(chain.indexOf(path)), path].map(shaderPath).join(' → ')}`);
        }
        if (files.includes(path)) return;
        const text = read(path);
        if (text === undefined) {
            throw new LinkError(askedBy ? `${askedBy}: includes "${shaderPath(path)}", which does not exist` : `no shader file ${shaderPath(path)}`);
        }
        files.push(path);
        const lines = text.replace(/\r\n?/g, '\n').replace(/\n$/, '').split('\n');
        let current: Segment | undefined;
        lines.forEach((line, index) => {
            const lineNumber = index + 1;
            if (VERSION.test(line)) {
                if (path !== entry || current !== undefined || version) {
                    throw new LinkError(`${shaderPath(path)}:${lineNumber}: #version belongs on the first line of the entry file only`);
                }
                version = line.trim();
                return;
            }
            const include = INCLUDE.exec(line);
            if (include) {
                current = undefined;
                splice(resolvePath(path, include[1], lineNumber), [...chain, path], `${shaderPath(path)}:${lineNumber}`);
                return;
            }
            if (!current) {
                current = { path, firstLine: lineNumber, lines: [] };
                segments.push(current);
            }
            current.lines.push(line);
        });
    };

    splice(normalizePath(entry), [], '');
    if (!version) throw new LinkError(`${shaderPath(entry)}:1: an entry file must start with #version`);
    return { entry: normalizePath(entry), version, files, segments };
}

/** The path a reader sees in the code panel and in mapped errors. */
export function shaderPath(path: string): string {
    return `shaders/${path}`;
}

function resolvePath(from: string, relative: string, lineNumber: number): string {
    const joined = [...from.split('/').slice(0, -1), ...relative.split('/')];
    const parts: string[] = [];
    for (const part of joined) {
        if (part === '..') {
            if (parts.length === 0) throw new LinkError(`${shaderPath(from)}:${lineNumber}: "${relative}" points outside shaders/`);
            parts.pop();
        } else if (part !== '.' && part !== '') {
            parts.push(part);
        }
    }
    return parts.join('/');
}

function normalizePath(path: string): string {
    return path.replace(/^shaders\//, '').replace(/^\.\//, '');
}
