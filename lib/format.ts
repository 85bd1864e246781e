// How knob labels and readouts write numbers (`ε = 1.0e-3`, `k = 0.30`, `MAX_STEPS = 128`); the
// schema fields in lib/scenes name them, and no "-0.00" ever shows.

export function formatExponent(x: number): string {
    return x.toExponential(1);
}

export function formatFixed(digits: number): (x: number) => string {
    return (x) => x.toFixed(digits).replace(/^-(0\.0*)$/, '$1');
}

export function formatInteger(x: number): string {
    return String(Math.round(x));
}
