// The field check's verdict: the largest |∇f| the GPU found over the visible region, against the
// Lipschitz factor the reader's code declares (MAP_LIPSCHITZ, 1 when it declares none). Steeper
// than that and rays can leap past surfaces; much gentler and every step is shorter than it could be.

/** Above L·(1 + this) the field outruns its promise: float32 differences of an exact field stay well inside. */
export const STEEP_MARGIN = 0.03;
/** Below L times this the bound is timid: the march takes more steps than the field needs. */
export const TIMID_SHARE = 0.7;

export type FieldVerdict = { kind: 'steep' | 'timid' | 'fine' | 'unknown'; message: string };

/** The L the reader's code declares with `#define MAP_LIPSCHITZ x`, or 1. */
export function declaredLipschitz(source: string): number {
    const match = /^[ \t]*#[ \t]*define[ \t]+MAP_LIPSCHITZ[ \t]+\(?\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*\)?[ \t]*(?:\/\/.*)?$/m.exec(source);
    const value = match ? Number(match[1]) : 1;
    return Number.isFinite(value) && value > 0 ? value : 1;
}

const digits = (x: number) => (x >= 10 ? x.toFixed(1) : x.toFixed(2));

/** The verdict on a maximum slope `most`, measured over `samples` points, for a field that declares L = `lipschitz`. */
export function fieldVerdict(most: number, samples: number, lipschitz: number): FieldVerdict {
    if (samples === 0 || !Number.isFinite(most)) {
        return { kind: 'unknown', message: 'field check: the field is not finite along the visible rays, so its slope cannot be measured' };
    }
    const where = `max |∇f| = ${digits(most)} over the visible region`;
    const promise = lipschitz === 1 ? '' : ` (your code declares MAP_LIPSCHITZ ${digits(lipschitz)})`;
    if (most > lipschitz * (1 + STEEP_MARGIN)) {
        return {
            kind: 'steep',
            message: `${where}${promise}: the field grows faster than distance, so rays can tunnel through thin parts. Divide it by ${digits(most)}, or write #define MAP_LIPSCHITZ ${digits(most)} above map().`,
        };
    }
    if (most < lipschitz * TIMID_SHARE) {
        return {
            kind: 'timid',
            message: `${where}${promise}: a timid bound. Each step covers ${Math.round((100 * most) / lipschitz)} % of the room there is, so the march takes more steps than it needs; #define MAP_LIPSCHITZ ${digits(most)} would take longer ones safely.`,
        };
    }
    return { kind: 'fine', message: `${where}${promise}: the field keeps its promise, so every step is safe and none is wasted.` };
}
