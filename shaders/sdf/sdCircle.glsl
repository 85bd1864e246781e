// shaders/sdf/sdCircle.glsl — Levels 1, 3 and 4: the sphere's formula with two components.
/* exact, L = 1. use: float sdCircle(vec2 p, float r) — distance to a circle of radius r at the origin */
float sdCircle(vec2 p, float r) {
    return length(p) - r;
}
