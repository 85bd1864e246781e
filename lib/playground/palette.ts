// The playground's palette: every primitive of shaders/sdf/ and operator of shaders/ops/, with its
// use, label and level read from its GLSL header and its twin's label, and a call to insert.
// The 2D ones stay in: on two of p's components they draw a prism along the third axis.
import type { FieldLabel } from '../labels.ts';
import { operatorLabels } from '../ops.ts';
import { primitiveLabels } from '../sdf.ts';
import { LIBRARY_SOURCES } from './library.ts';

export type PaletteEntry = {
    name: string;
    /** Its file under shaders/, e.g. sdf/sdSphere.glsl. */
    file: string;
    group: 'primitive' | 'operator';
    /** The GLSL signature, e.g. `float sdSphere(vec3 p, float r)`. */
    signature: string;
    /** What it is for, from the header's `use:` line. */
    use: string;
    kind: FieldLabel['kind'];
    /** L as the header states it: a number, or a formula of the arguments for a field that stretches space. */
    lipschitz: string;
    /** The level whose lesson first uses it. */
    level: number;
    /** The point it takes: 3D, 2D (two of p's components in the playground), or none for an operator on distances. */
    dims: 2 | 3 | null;
    /** The text the palette inserts at the cursor: an expression, or a statement that folds p. */
    insert: string;
};

// Arguments are the palette's own choice: sizes that fit the playground's default view.
const INSERTS: Record<string, string> = {
    sdSphere: 'sdSphere(p, 0.5)',
    sdBox: 'sdBox(p, vec3(0.4))',
    sdTorus: 'sdTorus(p, 0.6, 0.15)',
    sdPlane: 'sdPlane(p, vec3(0.0, 1.0, 0.0), 1.0)',
    sdEllipsoid: 'sdEllipsoid(p, vec3(0.6, 0.3, 0.4))',
    sdMandelbulb: 'sdMandelbulb(p, 8.0, 8)',
    sdMenger: 'sdMenger(p, 4)',
    sdCircle: 'sdCircle(p.xz, 0.4)',
    sdBox2: 'sdBox2(p.xz, vec2(0.4, 0.3))',
    sdSegment: 'sdSegment(p.xz, vec2(-0.5, 0.0), vec2(0.5, 0.0)) - 0.1',
    sdEquilateralTriangle: 'sdEquilateralTriangle(p.xy, 0.4)',
    sdEllipse: 'sdEllipse(p.xz, vec2(0.6, 0.3))',
    opUnion: 'opUnion(a, b)',
    opIntersection: 'opIntersection(a, b)',
    opSubtraction: 'opSubtraction(a, b)',
    opSmoothUnion: 'opSmoothUnion(a, b, 0.2)',
    opRepeat: 'p.xz = opRepeat(p.xz, vec2(2.0));',
    opMirror: 'p.xz = opMirror(p.xz);',
    opWave: 'p.xy = opWave(p.xy, 0.2, 4.0);',
};

const HEADER = /^\/\/ shaders\/\S+ — Levels? (\d)[^\n]*\n\/\*\s*(?:exact|bound|not a bound),\s*L\s*=\s*(.+?)\.\s*use:\s*([^—]+?)\s*—\s*([\s\S]*?)\s*\*\//;

function entry(file: string, group: PaletteEntry['group'], label: FieldLabel): PaletteEntry {
    const name = file.replace(/^.*\/|\.glsl$/g, '');
    const header = HEADER.exec(LIBRARY_SOURCES[file]);
    const insert = INSERTS[name];
    if (!header || !insert) throw new Error(`shaders/${file}: no palette header or insert for ${name}`);
    const [, level, lipschitz, signature, use] = header;
    return {
        name, file, group, signature: signature.replace(/\s+/g, ' '), use: use.replace(/\s+/g, ' '),
        kind: label.kind, lipschitz, level: Number(level), dims: /\bvec3\b/.test(signature) ? 3 : /\bvec2\b/.test(signature) ? 2 : null, insert,
    };
}

function entries(dir: string, group: PaletteEntry['group'], labels: Record<string, FieldLabel>): PaletteEntry[] {
    return Object.keys(LIBRARY_SOURCES).filter((file) => file.startsWith(`${dir}/`))
        .map((file) => entry(file, group, labels[file.slice(dir.length + 1, -'.glsl'.length)]))
        .sort((a, b) => onPlane(a) - onPlane(b) || a.level - b.level || a.name.localeCompare(b.name));
}

const onPlane = (e: PaletteEntry) => (e.dims === 2 ? 1 : 0);

/** Primitives (3D before 2D), then operators (on distances before folds of p), each in the order the course teaches them. */
export const PALETTE: readonly PaletteEntry[] = [...entries('sdf', 'primitive', primitiveLabels), ...entries('ops', 'operator', operatorLabels)];

