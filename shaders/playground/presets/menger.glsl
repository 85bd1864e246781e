// The Menger sponge by folding: a box, and at each level space is folded
// into one cell of a 3 × 3 × 3 grid, where a cross is cut through it. Four
// levels carve 8000 cubes from one map().
uniform float size; // slider 0.5 1.5 1.0

float map(vec3 p) {
    float d = sdBox(p, vec3(size));
    float scale = 1.0 / size;
    for (int level = 0; level < 4; level++) {
        // The fold: every point lands in the cell [-1, 1]^3 of this grid.
        vec3 a = mod(p * scale, 2.0) - 1.0;
        scale *= 3.0;
        // The cross: three square bars through the cell's middle third, cut
        // away from the box.
        vec3 r = abs(1.0 - 3.0 * abs(a));
        float bars = min(max(r.x, r.y), min(max(r.y, r.z), max(r.z, r.x)));
        d = max(d, (bars - 1.0) / scale);
    }
    return d;
}
