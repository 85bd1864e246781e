// shaders/sdf/sdPlane.glsl — Level 3's reference scenes: the ground under the sphere.
/* exact, L = 1. use: float sdPlane(vec3 p, vec3 n, float h) — signed distance to the plane dot(p, n) = −h, n of unit length, positive on n's side */
float sdPlane(vec3 p, vec3 n, float h) {
    return dot(p, n) + h;
}
