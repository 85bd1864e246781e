// shaders/sdf/sdBox2.glsl — Levels 1–2: the 2D box (sdBox is left for the 3D one).
/* exact, L = 1. use: float sdBox2(vec2 p, vec2 halfSize) — distance to an axis-aligned box centred at the origin */
float sdBox2(vec2 p, vec2 halfSize) {
    vec2 d = abs(p) - halfSize;
    return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}
