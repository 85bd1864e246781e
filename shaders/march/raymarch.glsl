// shaders/march/raymarch.glsl — sphere tracing, the golden key of Level 3.
/* use: March raymarch(vec3 ro, vec3 rd) — march the scene's float map(vec3 p) from ro along the
   unit direction rd. Knobs: MAX_STEPS, SURFACE_EPSILON (relative: a hit is map < ε·t) and FAR_LIMIT. */
#include "march.glsl"

March raymarch(vec3 ro, vec3 rd) {
    float t = 0.0;
    if (!marchDirectionIsUsable(dot(rd, rd))) return March(0.0, 0, MARCH_MISS);
    for (int i = 0; i < MAX_STEPS; i++) {
        float d = map(ro + t * rd) / MAP_LIPSCHITZ;
        if (!marchValueIsFinite(d)) return March(t, i + 1, MARCH_MISS);
        if (marchReachedSurface(d, t)) return March(marchSurfaceDepth(t, d), i + 1, MARCH_HIT);
        t += d;
        if (t > FAR_LIMIT) return March(t, i + 1, MARCH_MISS);
    }
    return March(t, MAX_STEPS, MARCH_OUT_OF_STEPS);
}
