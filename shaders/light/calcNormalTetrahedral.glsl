// shaders/light/calcNormalTetrahedral.glsl — Level 4: the gradient from four samples on a tetrahedron.
/* use: vec3 calcNormalTetrahedral(vec3 p, float h) — the unit normal of the scene's map() at p from four
   samples h away on the corners of a tetrahedron (4 evaluations, error ∝ h, like forward differences'
   but smaller); vec3(0) where the field is flat */
vec3 calcNormalTetrahedral(vec3 p, float h) {
    // Their weighted sum is the gradient times 4h: each corner k adds k (k·∇f) h, and Σ k kᵀ = 4 I.
    vec2 k = vec2(1.0, -1.0);
    vec3 g = k.xyy * map(p + h * k.xyy)
           + k.yyx * map(p + h * k.yyx)
           + k.yxy * map(p + h * k.yxy)
           + k.xxx * map(p + h * k.xxx);
    float len = length(g);
    return len > 0.0 ? g / len : vec3(0.0);
}
