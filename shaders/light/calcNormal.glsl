// shaders/light/calcNormal.glsl — Level 4: which way the surface faces, asked of the field itself.
/* use: vec3 calcNormal(vec3 p, float t) — the unit normal of the scene's map() at a hit p reached at ray
   distance t: the tetrahedral 4-sample gradient estimate; vec3(0) where the field is flat */
#include "../march/march.glsl"

vec3 calcNormal(vec3 p, float t) {
    // The offset grows with t, as the surface epsilon and a pixel's footprint do, and stays a
    // thousand float32 steps above what float32 resolves at p, so far from the origin the four
    // samples neither coincide (0/0) nor drown in rounding noise.
    float h = max(1e-3 * t, 1024.0 * FLOAT32_RESOLUTION * max(length(p), 1.0));
    // Four corners of a tetrahedron: their weighted sum is the gradient times 4h, in four samples.
    vec2 k = vec2(1.0, -1.0);
    vec3 g = k.xyy * map(p + h * k.xyy)
           + k.yyx * map(p + h * k.yyx)
           + k.yxy * map(p + h * k.yxy)
           + k.xxx * map(p + h * k.xxx);
    float len = length(g);
    return len > 0.0 ? g / len : vec3(0.0);
}
