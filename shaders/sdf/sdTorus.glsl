// shaders/sdf/sdTorus.glsl — Levels 4–5: a ring around the y axis.
/* exact, L = 1. use: float sdTorus(vec3 p, vec2 t) — distance to a torus at the origin in the xz plane,
   t = (R, r): R from the centre to the tube's middle, r the tube's radius */
float sdTorus(vec3 p, vec2 t) {
    vec2 q = vec2(length(p.xz) - t.x, p.y);
    return length(q) - t.y;
}
