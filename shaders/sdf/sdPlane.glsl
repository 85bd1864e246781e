// shaders/sdf/sdPlane.glsl — Levels 4–5: the ground under a scene.
/* exact, L = 1. use: float sdPlane(vec3 p, vec3 n, float h) — signed distance to the plane
   dot(p, n) + h = 0, positive on the side the unit normal n points to (n must have length 1) */
float sdPlane(vec3 p, vec3 n, float h) {
    return dot(p, n) + h;
}
