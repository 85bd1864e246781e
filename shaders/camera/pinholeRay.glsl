// shaders/camera/pinholeRay.glsl — Level 3: one ray per pixel from a pinhole camera.
/* use: vec3 pinholeRay(vec3 forward, vec2 uv, float focal) — the unit direction through screen point
   uv (x right, y up, the shorter side spanning [-1, 1]) for a camera looking along forward, world up +y */
vec3 pinholeRay(vec3 forward, vec2 uv, float focal) {
    vec3 w = normalize(forward);
    vec3 u = normalize(cross(w, vec3(0.0, 1.0, 0.0)));
    vec3 v = cross(u, w);
    return normalize(uv.x * u + uv.y * v + focal * w);
}
