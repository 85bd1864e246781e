// shaders/analysis/gradientSimplex2.glsl — Level 4: the tetrahedral estimate's flat form, on a triangle.
/* use: vec2 gradientSimplex2(vec2 p, float h) — ∇map at p from samples h away at the corners of an
   equilateral triangle around p, of the scene's float map(vec2 p): 3 evaluations, error ∝ h (the
   corners' third moments do not cancel, as central differences' do) */
vec2 gradientSimplex2(vec2 p, float h) {
    // Each corner k adds k (k·∇f) h, and the three unit corners 120° apart sum k kᵀ to 3/2 I.
    const vec2 K0 = vec2(1.0, 0.0);
    const vec2 K1 = vec2(-0.5, 0.8660254037844386);
    const vec2 K2 = vec2(-0.5, -0.8660254037844386);
    vec2 g = K0 * map(p + h * K0) + K1 * map(p + h * K1) + K2 * map(p + h * K2);
    return g / (1.5 * h);
}
