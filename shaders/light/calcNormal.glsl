// shaders/light/calcNormal.glsl — Level 4: which way the surface faces, asked of the field itself.
/* use: vec3 calcNormal(vec3 p, float t) — the unit normal of the scene's map() at a hit p reached at ray
   distance t: the tetrahedral 4-sample gradient estimate; vec3(0) where the field is flat */
#include "../march/march.glsl"
#include "calcNormalTetrahedral.glsl"

vec3 calcNormal(vec3 p, float t) {
    // The offset grows with t, as the surface epsilon and a pixel's footprint do, and stays a
    // thousand float32 steps above what float32 resolves at p, so far from the origin the four
    // samples neither coincide (0/0) nor drown in rounding noise.
    float h = max(1e-3 * t, 1024.0 * FLOAT32_RESOLUTION * max(length(p), 1.0));
    return calcNormalTetrahedral(p, h);
}
