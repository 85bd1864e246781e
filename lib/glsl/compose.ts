// Composes a linked shader into the one source string handed to the driver: `#version` first,
// then the knob and feature `#define`s, then every segment behind a `#line` marker so that the
// driver's line numbers map back to shaders/<file>:<line>.
import { type LinkedShader, shaderPath } from './link.ts';

/** A define's value as GLSL text; `true` defines a bare flag, `false` leaves it out. */
export type Defines = Record<string, string | boolean>;

export type ComposedShader = {
    source: string;
    /** Source-string number n (as in `#line L n`) is files[n - 1]; 0 is the define prelude. */
    files: string[];
};

export function composeShader(linked: LinkedShader, defines: Defines = {}): ComposedShader {
    const out = [linked.version, ...defineLines(defines)];
    for (const segment of linked.segments) {
        // In GLSL ES 3.00, `#line L n` makes the *next* line number L of source string n.
        out.push(`#line ${segment.firstLine} ${linked.files.indexOf(segment.path) + 1}`);
        out.push(...segment.lines);
    }
    return { source: out.join('\n') + '\n', files: linked.files.map(shaderPath) };
}

export function defineLines(defines: Defines): string[] {
    return Object.entries(defines)
        .filter(([, value]) => value !== false)
        .map(([name, value]) => (value === true ? `#define ${name}` : `#define ${name} ${value}`));
}

/** A GLSL float literal for x: always with a point or exponent, exact enough to round-trip float32. */
export function glslFloat(x: number): string {
    if (!Number.isFinite(x)) throw new RangeError(`not a finite number: ${x}`);
    const magnitude = Math.abs(x);
    if (magnitude !== 0 && (magnitude < 1e-3 || magnitude >= 1e6)) {
        const [mantissa, exponent] = x.toExponential(8).split('e');
        return `${withPoint(mantissa.replace(/0+$/, ''))}e${Number(exponent)}`;
    }
    return withPoint(String(Number(x.toPrecision(9))));
}

function withPoint(text: string): string {
    if (text.endsWith('.')) return `${text}0`;
    return text.includes('.') ? text : `${text}.0`;
}

/** A GLSL int literal; fractions are rounded, so a knob can never write `12.5` where an int belongs. */
export function glslInt(x: number): string {
    if (!Number.isFinite(x)) throw new RangeError(`not a finite number: ${x}`);
    return String(Math.round(x));
}
