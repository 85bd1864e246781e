// A small GLSL highlighter for the code panel: splits a line into classed tokens, as DOM nodes
// (never HTML strings), so nothing in the source can become markup.
import { element } from './figure.ts';

const KEYWORDS = new Set(
    ('const uniform in out inout precision highp mediump lowp if else for while do return break continue ' +
        'discard struct void bool int uint float vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 mat2 mat3 mat4 ' +
        'sampler2D true false').split(' '),
);

const TOKEN = /(\/\/.*$|\/\*.*?(\*\/|$))|(^\s*#.*$)|(\b\d+\.?\d*(?:[eE][+-]?\d+)?\b|\.\d+(?:[eE][+-]?\d+)?\b)|([A-Za-z_]\w*)(?=\s*\()|([A-Za-z_]\w*)/g;

export function highlightLine(line: string): Node[] {
    const nodes: Node[] = [];
    let last = 0;
    for (const match of line.matchAll(TOKEN)) {
        const index = match.index ?? 0;
        if (index > last) nodes.push(document.createTextNode(line.slice(last, index)));
        const [text, comment, , directive, number, call, word] = match;
        const kind = comment ? 'tok-comment' : directive ? 'tok-directive' : number ? 'tok-number'
            : call ? (KEYWORDS.has(call) ? 'tok-keyword' : 'tok-call')
            : word && KEYWORDS.has(word) ? 'tok-keyword' : '';
        nodes.push(kind ? element('span', kind, text) : document.createTextNode(text));
        last = index + text.length;
    }
    if (last < line.length) nodes.push(document.createTextNode(line.slice(last)));
    return nodes;
}
