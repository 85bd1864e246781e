// shaders/ops/opRepeat.glsl — Level 2: infinite copies from one, by folding space into a cell.
/* exact, L = 1. use: vec2 opRepeat(vec2 p, vec2 period) — the point's place in its cell, centred; evaluate the
   shape there. Exact for a shape symmetric in its cell and inside it; otherwise the field jumps at the cell borders */
vec2 opRepeat(vec2 p, vec2 period) {
    return mod(p + 0.5 * period, period) - 0.5 * period;
}
