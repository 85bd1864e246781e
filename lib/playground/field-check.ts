// The field check's verdict on what the GPU measured along the visible rays: a field that is no
// field (discarded, not a number, constant, or around the camera), then the largest |∇f| against the
// Lipschitz factor the reader's code declares (MAP_LIPSCHITZ, 1 when it declares none). Steeper than
// that and rays can leap past surfaces; much gentler and every step is shorter than it could be.
// Any factor it suggests is at least the slope it measured, so following it stays safe.
import { glslFloat } from '../glsl/compose.ts';
import type { Vec3 } from '../vec.ts';

/** Above L·(1 + this) the field outruns its promise: float32 differences of an exact field stay well inside. */
export const STEEP_MARGIN = 0.03;
/** Below L times this the bound is timid: the march takes more steps than the field needs. */
export const TIMID_SHARE = 0.7;
/** A largest |∇f| at most this is a field that does not change: it has no surface to find. */
export const FLAT_SLOPE = 1e-6;

export type FieldVerdict = { kind: 'discarded' | 'inside' | 'not-a-number' | 'flat' | 'steep' | 'timid' | 'fine'; message: string };

/** What the check's rays found. */
export type FieldSamples = {
    /** The rays the check sent, and those whose pixel map() did not discard. */
    rays: number;
    written: number;
    hits: number;
    /** map() at the camera. */
    atEye: number;
    /** The largest finite |∇f| seen; 0 when none was. */
    most: number;
    /** On each ray that met a value that is not a finite number, the first point where it did. */
    broken: Vec3[];
};

/** The L the reader's code declares with `#define MAP_LIPSCHITZ x`, or 1. */
export function declaredLipschitz(source: string): number {
    const match = /^[ \t]*#[ \t]*define[ \t]+MAP_LIPSCHITZ[ \t]+\(?\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*\)?[ \t]*(?:\/\/.*)?$/m.exec(source);
    const value = match ? Number(match[1]) : 1;
    return Number.isFinite(value) && value > 0 ? value : 1;
}

const digits = (x: number) => (x >= 10 ? x.toFixed(1) : x >= 0.01 ? x.toFixed(2) : x.toPrecision(2));
const share = (part: number, whole: number) => `${Math.max(1, Math.round((100 * part) / whole))} %`;
const point = (p: Vec3) => `(${p.map((x) => x.toFixed(2)).join(', ')})`;

/** x rounded up to three significant digits, as a GLSL float: a factor that is never below the slope it covers. */
export function factorAbove(x: number): string {
    const unit = 10 ** (Math.floor(Math.log10(x)) - 2);
    return glslFloat(Number((Math.ceil(x / unit - 1e-9) * unit).toPrecision(3)));
}

export function fieldVerdict(found: FieldSamples, lipschitz: number): FieldVerdict {
    const { rays, written, hits, atEye, most, broken } = found;
    if (written < rays) {
        return {
            kind: 'discarded',
            message: `field check: map() discards ${written === 0 ? 'every pixel' : `the pixels of ${share(rays - written, rays)} of the rays checked`}, so those stay empty and unmeasured. discard throws a pixel away; map() must return a distance for every point.`,
        };
    }
    if (atEye < 0) {
        return {
            kind: 'inside',
            message: `field check: no surface in view: the camera is inside the shape (map() is ${atEye.toPrecision(2)} there), so every ray stops where it starts. Move the camera further out, or make the shape smaller.`,
        };
    }
    if (broken.length > 0) {
        const finite = most > 0 ? ` Where it is finite, max |∇f| = ${digits(most)}.` : '';
        return {
            kind: 'not-a-number',
            message: `field check: map() is not a number (NaN) or infinite on ${share(broken.length, rays)} of the rays checked, at points such as ${point(nearest(broken))}${region(broken)}. A ray stops there as a miss, so that part of the picture stays empty: look for sqrt or log of a negative number, pow of a negative base, or a division by zero.${finite}`,
        };
    }
    if (most <= FLAT_SLOPE) {
        return {
            kind: 'flat',
            message: `field check: map() does not change over the visible region (it is ${digits(atEye)} at the camera, and |∇f| = 0): a field that stays the same has no surface to find, so no ray meets one and no MAP_LIPSCHITZ helps. map() must vary with p, as length(p) - 1.0 does.`,
        };
    }
    const seen = hits === 0 ? 'no surface in view (no ray meets one), and ' : '';
    const where = `${seen}max |∇f| = ${digits(most)} over the visible region`;
    const promise = lipschitz === 1 ? '' : ` (your code declares MAP_LIPSCHITZ ${digits(lipschitz)})`;
    if (most > lipschitz * (1 + STEEP_MARGIN)) {
        return {
            kind: 'steep',
            message: `${where}${promise}: the field grows faster than distance, so rays can tunnel through thin parts. Divide it by ${factorAbove(most)}, or write #define MAP_LIPSCHITZ ${factorAbove(most)} above map().`,
        };
    }
    if (most < lipschitz * TIMID_SHARE) {
        return {
            kind: 'timid',
            message: `${where}${promise}: a timid bound. Each step covers ${Math.round((100 * most) / lipschitz)} % of the room there is, so the march takes more steps than it needs; #define MAP_LIPSCHITZ ${factorAbove(most)} would take longer ones safely.`,
        };
    }
    return { kind: 'fine', message: `${where}${promise}: the field keeps its promise, so every step is safe and none is wasted.` };
}

/** The broken point nearest the origin the camera looks at. */
function nearest(points: Vec3[]): Vec3 {
    return points.reduce((best, p) => (Math.hypot(...p) < Math.hypot(...best) ? p : best));
}

/** The side of each axis plane that every broken point lies on, in words (`, where x > 0 at every one`), if any. */
function region(points: Vec3[]): string {
    const sides = (['x', 'y', 'z'] as const).flatMap((axis, i) => {
        if (points.every((p) => p[i] > 0)) return [`${axis} > 0`];
        if (points.every((p) => p[i] < 0)) return [`${axis} < 0`];
        return [];
    });
    return sides.length === 0 || points.length < 2 ? '' : `, and at every ray's first such point ${sides.join(' and ')}`;
}
