// shaders/sdf/sdTorus.glsl — Level 3's reference scenes: a thin ring that grazing rays barely touch.
/* exact, L = 1. use: float sdTorus(vec3 p, float R, float r) — distance to a torus about the y axis, ring radius R, tube radius r */
float sdTorus(vec3 p, float R, float r) {
    vec2 q = vec2(length(p.xz) - R, p.y);
    return length(q) - r;
}
