// shaders/light/calcNormalCentral.glsl — Level 4: the gradient by central differences.
/* use: vec3 calcNormalCentral(vec3 p, float h) — the unit normal of the scene's map() at p from a pair of
   samples ±h along each axis (6 evaluations, error ∝ h²); vec3(0) where the field is flat */
vec3 calcNormalCentral(vec3 p, float h) {
    vec2 e = vec2(h, 0.0);
    vec3 g = vec3(map(p + e.xyy) - map(p - e.xyy),
                  map(p + e.yxy) - map(p - e.yxy),
                  map(p + e.yyx) - map(p - e.yyx));
    float len = length(g);
    return len > 0.0 ? g / len : vec3(0.0);
}
