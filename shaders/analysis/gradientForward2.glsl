// shaders/analysis/gradientForward2.glsl — Level 4: the gradient of a flat field by forward differences.
/* use: vec2 gradientForward2(vec2 p, float h) — ∇map at p from the centre and one sample h along each axis
   of the scene's float map(vec2 p): 3 evaluations, error ∝ h */
vec2 gradientForward2(vec2 p, float h) {
    float centre = map(p);
    return (vec2(map(p + vec2(h, 0.0)), map(p + vec2(0.0, h))) - centre) / h;
}
