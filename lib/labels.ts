// How a twin declares what its GLSL file's header says: exact, bound or not a bound, and its
// Lipschitz constant L (|f(p) − f(q)| ≤ L·|p − q|), with an example field that tests sample to check the claim.
import type { Vec } from './vec.ts';

export type FieldLabel = {
    /** exact: the distance; bound: never more than it; not-a-bound: L > 1, so it can overstate (f / L is a bound). */
    kind: 'exact' | 'bound' | 'not-a-bound';
    lipschitz: number;
    dims: 2 | 3;
    /** A field built with the function and typical arguments, sampled by the Lipschitz test. */
    example: (p: Vec) => number;
};
