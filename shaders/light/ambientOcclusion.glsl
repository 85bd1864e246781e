// shaders/light/ambientOcclusion.glsl — Level 4: how open a point's surroundings are.
/* use: float ambientOcclusion(vec3 p, vec3 n) — 1 where the space above the surface point p (unit normal n)
   is open, less where map() says other surfaces crowd it: five samples along n */
float ambientOcclusion(vec3 p, vec3 n) {
    float occlusion = 0.0;
    float weight = 1.0;
    for (int i = 1; i <= 5; i++) {
        // On an open surface the field at height h above it is h; anything less is something nearby.
        float h = 0.02 + 0.1 * float(i);
        occlusion += weight * (h - map(p + h * n));
        weight *= 0.65;
    }
    return clamp(1.0 - 1.6 * occlusion, 0.0, 1.0);
}
