// Float64 twins of the colour maps in shaders/color/ that a page also needs on the CPU (legends).

const VIRIDIS = [
    [0.2777273272234177, 0.005407344544966578, 0.3340998053353061],
    [0.1050930431085774, 1.404613529898575, 1.384590162594685],
    [-0.3308618287255563, 0.214847559468213, 0.09509516302823659],
    [-4.634230498983486, -5.799100973351585, -19.33244095627987],
    [6.228269936347081, 14.17993336680509, 56.69055260068105],
    [4.776384997670288, -13.74514537774601, -65.35303263337234],
    [-5.435455855934631, 4.645852612178535, 26.3124352495832],
] as const;

/** shaders/color/viridis.glsl — the same polynomial, evaluated by Horner's rule as the GLSL does. */
export function viridis(x: number): [number, number, number] {
    const t = Math.min(1, Math.max(0, x));
    const channel = (c: 0 | 1 | 2) => VIRIDIS.reduceRight((sum, row) => row[c] + t * sum, 0);
    return [channel(0), channel(1), channel(2)];
}
