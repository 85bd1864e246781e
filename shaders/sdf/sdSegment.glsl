// shaders/sdf/sdSegment.glsl — Levels 1, 2 and 4: a line segment; subtract a radius for a capsule.
/* exact, L = 1. use: float sdSegment(vec2 p, vec2 a, vec2 b) — distance to the segment from a to b (never negative) */
float sdSegment(vec2 p, vec2 a, vec2 b) {
    vec2 pa = p - a, ba = b - a;
    float h = clamp(dot(pa, ba) / max(dot(ba, ba), 1e-12), 0.0, 1.0);
    return length(pa - ba * h);
}
