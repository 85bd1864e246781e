// Float64 twins of Level 5's fractal fields, shaders/sdf/sdMandelbulb.glsl and sdMenger.glsl,
// each labelled as its GLSL header is; lib/sdf.ts lists the labels with the other primitives.
import type { FieldLabel } from './labels.ts';
import { sdBox } from './sdf.ts';
import type { Vec3 } from './vec.ts';

export const MANDELBULB_BAILOUT = 2;
/**
 * sdMandelbulb.glsl's header: at power 8 and 8 iterations |∇f| stays below this outside the set
 * (sampled; it is above 1 at about one point in twelve). Inside, where orbits never escape, the
 * estimate has no slope bound at all, but a march stops before it reads a value there.
 */
export const MANDELBULB_LIPSCHITZ = 4;

/** shaders/sdf/sdMandelbulb.glsl — an estimate from the running derivative, not a bound. */
export function sdMandelbulb(p: Vec3, power: number, iterations: number): number {
    let [x, y, z] = p;
    let dr = 1;
    let r = Math.max(Math.hypot(x, y, z), 1e-20);
    for (let i = 0; i < iterations && r <= MANDELBULB_BAILOUT; i++) {
        dr = power * r ** (power - 1) * dr + 1;
        const theta = power * Math.acos(Math.min(Math.max(z / r, -1), 1));
        const phi = power * Math.atan2(y, x);
        const zr = r ** power;
        [x, y, z] = [zr * Math.sin(theta) * Math.cos(phi) + p[0], zr * Math.sin(theta) * Math.sin(phi) + p[1], zr * Math.cos(theta) + p[2]];
        r = Math.max(Math.hypot(x, y, z), 1e-20);
    }
    return (0.5 * Math.log(r) * r) / dr;
}

/** shaders/sdf/sdMenger.glsl — a bound: folds and a scale by 3, undone on the cube's distance. */
export function sdMenger(point: Vec3, iterations: number): number {
    let p = [...point];
    let scale = 1;
    for (let i = 0; i < iterations; i++) {
        p = p.map(Math.abs);
        if (p[0] < p[1]) [p[0], p[1]] = [p[1], p[0]];
        if (p[0] < p[2]) [p[0], p[2]] = [p[2], p[0]];
        if (p[1] < p[2]) [p[1], p[2]] = [p[2], p[1]];
        p = [3 * p[0] - 2, 3 * p[1] - 2, 3 * p[2]];
        if (p[2] > 1) p[2] -= 2;
        scale *= 3;
    }
    return sdBox(p as unknown as Vec3, [1, 1, 1]) / scale;
}

/** A function, not a constant, so lib/sdf.ts can list these whichever of the two modules loads first. */
export function fractalLabels(): Record<string, FieldLabel> {
    return {
        sdMandelbulb: { kind: 'not-a-bound', lipschitz: MANDELBULB_LIPSCHITZ, dims: 3, example: (p) => Math.max(sdMandelbulb(p as Vec3, 8, 8), 0) },
        sdMenger: { kind: 'bound', lipschitz: 1, dims: 3, example: (p) => sdMenger(p as Vec3, 4) },
    };
}
