// Plain-array vectors, [x, y] or [x, y, z], in float64: the twins' arithmetic.

export type Vec = readonly number[];
export type Vec2 = readonly [number, number];
export type Vec3 = readonly [number, number, number];

// Each operation is written out for two and three components, as GLSL's are: the twins run these in
// their inner loops, where a.map with a callback took several times longer and made more garbage.

export function add<V extends Vec>(a: V, b: V): V {
    if (a.length === 3) return [a[0] + b[0], a[1] + b[1], a[2] + b[2]] as unknown as V;
    if (a.length === 2) return [a[0] + b[0], a[1] + b[1]] as unknown as V;
    return a.map((x, i) => x + b[i]) as unknown as V;
}

export function sub<V extends Vec>(a: V, b: V): V {
    if (a.length === 3) return [a[0] - b[0], a[1] - b[1], a[2] - b[2]] as unknown as V;
    if (a.length === 2) return [a[0] - b[0], a[1] - b[1]] as unknown as V;
    return a.map((x, i) => x - b[i]) as unknown as V;
}

export function scale<V extends Vec>(a: V, s: number): V {
    if (a.length === 3) return [a[0] * s, a[1] * s, a[2] * s] as unknown as V;
    if (a.length === 2) return [a[0] * s, a[1] * s] as unknown as V;
    return a.map((x) => x * s) as unknown as V;
}

/** a + t·d: the point at parameter t along a ray. */
export function along<V extends Vec>(origin: V, direction: V, t: number): V {
    if (origin.length === 3) return [origin[0] + t * direction[0], origin[1] + t * direction[1], origin[2] + t * direction[2]] as unknown as V;
    if (origin.length === 2) return [origin[0] + t * direction[0], origin[1] + t * direction[1]] as unknown as V;
    return origin.map((x, i) => x + t * direction[i]) as unknown as V;
}

export function dot(a: Vec, b: Vec): number {
    let sum = 0;
    for (let i = 0; i < a.length; i++) sum += a[i] * b[i];
    return sum;
}

/** GLSL's length, the square root of the dot product (Math.hypot with a spread is several times slower). */
export function length(a: Vec): number {
    return Math.sqrt(dot(a, a));
}

export function normalize<V extends Vec>(a: V): V {
    return scale(a, 1 / length(a));
}

export function cross(a: Vec3, b: Vec3): Vec3 {
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** The same direction as an angle in [−π, π), unchanged when already there: a yaw may be turned round and round. */
export function wrapAngle(a: number): number {
    return a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));
}
