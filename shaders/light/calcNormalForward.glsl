// shaders/light/calcNormalForward.glsl — Level 4: the gradient by forward differences.
/* use: vec3 calcNormalForward(vec3 p, float h) — the unit normal of the scene's map() at p from the centre
   and one sample h along each axis (4 evaluations, error ∝ h); vec3(0) where the field is flat */
vec3 calcNormalForward(vec3 p, float h) {
    vec2 e = vec2(h, 0.0);
    float centre = map(p);
    vec3 g = vec3(map(p + e.xyy), map(p + e.yxy), map(p + e.yyx)) - centre;
    float len = length(g);
    return len > 0.0 ? g / len : vec3(0.0);
}
