// shaders/ops/opMirror.glsl — Level 2: one half of a shape, and its reflection for free.
/* exact, L = 1. use: vec2 opMirror(vec2 p) — reflects the left half-plane onto the right; evaluate the shape there.
   Exact for a shape on the x ≥ 0 side; one that crosses the axis has its left side replaced, and stays a bound */
vec2 opMirror(vec2 p) {
    return vec2(abs(p.x), p.y);
}
