// shaders/march/raymarch.glsl — sphere tracing, the golden key of Level 3.
/* use: March raymarch(vec3 ro, vec3 rd) — march the scene's float map(vec3 p) from ro along the
   unit direction rd. Knobs: MAX_STEPS, SURFACE_EPSILON (relative: a hit is map < ε·t) and FAR_LIMIT. */
#include "march.glsl"

March raymarch(vec3 ro, vec3 rd) {
    float t = 0.0;
    float lengthSquared = dot(rd, rd);
    // A zero or non-finite direction goes nowhere: a miss, never a NaN.
    if (!(lengthSquared > 0.0 && marchValueIsFinite(lengthSquared))) return March(0.0, 0, MARCH_MISS);
    for (int i = 0; i < MAX_STEPS; i++) {
        float d = map(ro + t * rd) / MAP_LIPSCHITZ;
        if (!marchValueIsFinite(d)) return March(t, i + 1, MARCH_MISS);
        // At t = 0 the threshold is 0: a camera inside a surface (d < 0) is a hit at t = 0.
        if (d <= max(SURFACE_EPSILON, FLOAT32_RESOLUTION) * t) return March(t, i + 1, MARCH_HIT);
        t += d;
        if (t > FAR_LIMIT) return March(t, i + 1, MARCH_MISS);
    }
    return March(t, MAX_STEPS, MARCH_OUT_OF_STEPS);
}
