// shaders/analysis/gradientCentral2.glsl — Level 4: the gradient of a flat field by central differences.
/* use: vec2 gradientCentral2(vec2 p, float h) — ∇map at p from samples ±h along each axis of the scene's
   float map(vec2 p): 4 evaluations, error ∝ h² */
vec2 gradientCentral2(vec2 p, float h) {
    vec2 dx = vec2(h, 0.0), dy = vec2(0.0, h);
    return vec2(map(p + dx) - map(p - dx), map(p + dy) - map(p - dy)) / (2.0 * h);
}
