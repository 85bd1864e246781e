// Analytic first roots of a ray against the reference scenes' shapes, in float64: each surface is
// the zero set of a polynomial in t along the ray (degree 1 plane, 2 sphere and ellipsoid, 4 torus),
// and its real roots are isolated between the roots of its derivative, then bisected.
import { type Vec3, dot } from './vec.ts';

/** Coefficients, constant first: c[0] + c[1]·t + c[2]·t² + … */
export type Polynomial = number[];

function evaluate(c: Polynomial, t: number): number {
    let value = 0;
    for (let i = c.length - 1; i >= 0; i--) value = value * t + c[i];
    return value;
}

function derivative(c: Polynomial): Polynomial {
    return c.slice(1).map((coefficient, i) => coefficient * (i + 1));
}

function multiply(a: Polynomial, b: Polynomial): Polynomial {
    const product = new Array<number>(a.length + b.length - 1).fill(0);
    a.forEach((x, i) => b.forEach((y, j) => (product[i + j] += x * y)));
    return product;
}

function addPolynomials(a: Polynomial, b: Polynomial): Polynomial {
    return Array.from({ length: Math.max(a.length, b.length) }, (_, i) => (a[i] ?? 0) + (b[i] ?? 0));
}

/** The real roots of c in [lo, hi], ascending; a root where c only touches zero is not one. */
export function realRoots(c: Polynomial, lo: number, hi: number): number[] {
    while (c.length > 1 && c[c.length - 1] === 0) c = c.slice(0, -1);
    if (c.length <= 1) return [];
    if (c.length === 2) {
        const t = -c[0] / c[1];
        return t >= lo && t <= hi ? [t] : [];
    }
    // Between consecutive critical points c is monotone: at most one crossing each.
    const breaks = [lo, ...realRoots(derivative(c), lo, hi), hi];
    const roots: number[] = [];
    for (let i = 0; i + 1 < breaks.length; i++) {
        let a = breaks[i];
        let b = breaks[i + 1];
        let fa = evaluate(c, a);
        if (fa === 0) {
            if (roots.at(-1) !== a) roots.push(a);
            continue;
        }
        if (Math.sign(fa) === Math.sign(evaluate(c, b))) continue;
        for (let k = 0; k < 200 && b - a > 1e-15 * Math.max(1, Math.abs(a)); k++) {
            const mid = 0.5 * (a + b);
            const fm = evaluate(c, mid);
            if (Math.sign(fm) === Math.sign(fa)) {
                a = mid;
                fa = fm;
            } else {
                b = mid;
            }
        }
        roots.push(0.5 * (a + b));
    }
    return roots;
}

/** |ro + t·rd − centre|² − radius², as a polynomial in t. */
export function spherePolynomial(ro: Vec3, rd: Vec3, centre: Vec3, radius: number): Polynomial {
    const o: Vec3 = [ro[0] - centre[0], ro[1] - centre[1], ro[2] - centre[2]];
    return [dot(o, o) - radius * radius, 2 * dot(o, rd), dot(rd, rd)];
}

/** dot(ro + t·rd, n) + h. */
export function planePolynomial(ro: Vec3, rd: Vec3, n: Vec3, h: number): Polynomial {
    return [dot(ro, n) + h, dot(rd, n)];
}

/** |(ro + t·rd) / axes|² − 1. */
export function ellipsoidPolynomial(ro: Vec3, rd: Vec3, axes: Vec3): Polynomial {
    const o: Vec3 = [ro[0] / axes[0], ro[1] / axes[1], ro[2] / axes[2]];
    const d: Vec3 = [rd[0] / axes[0], rd[1] / axes[1], rd[2] / axes[2]];
    return [dot(o, o) - 1, 2 * dot(o, d), dot(d, d)];
}

/** (|x|² + R² − r²)² − 4R²(x² + z²) for x = ro + t·rd: the torus about the y axis. */
export function torusPolynomial(ro: Vec3, rd: Vec3, R: number, r: number): Polynomial {
    const lengthSquared = addPolynomials(spherePolynomial(ro, rd, [0, 0, 0], 0), [R * R - r * r]);
    const radial: Polynomial = [ro[0] * ro[0] + ro[2] * ro[2], 2 * (ro[0] * rd[0] + ro[2] * rd[2]), rd[0] * rd[0] + rd[2] * rd[2]];
    return addPolynomials(multiply(lengthSquared, lengthSquared), radial.map((x) => -4 * R * R * x));
}

/**
 * The first t in [0, far] at which the ray enters any of the shapes (each polynomial negative
 * inside), or null. A ray that starts inside has root 0.
 */
export function firstRoot(polynomials: Polynomial[], far: number): number | null {
    let first: number | null = null;
    for (const c of polynomials) {
        const candidates = evaluate(c, 0) <= 0 ? [0] : realRoots(c, 0, far);
        if (candidates.length > 0 && (first === null || candidates[0] < first)) first = candidates[0];
    }
    return first;
}
