// shaders/sdf/sdSphere.glsl — Levels 3–4.
/* exact, L = 1. use: float sdSphere(vec3 p, float r) — distance to a sphere of radius r at the origin */
float sdSphere(vec3 p, float r) {
    return length(p) - r;
}
