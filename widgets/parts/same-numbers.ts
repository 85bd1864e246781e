// An overlay repaints only when what it shows changed: the numbers it was drawn from last time,
// against the numbers it would be drawn from now.
export function sameNumbers(a: readonly number[], b: readonly number[]): boolean {
    return a.length === b.length && a.every((x, i) => x === b[i]);
}
