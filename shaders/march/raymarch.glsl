// shaders/march/raymarch.glsl — sphere tracing, the golden key of Level 3.
/* use: March raymarch(vec3 ro, vec3 rd) — march the scene's float map(vec3 p) from ro along the
   unit direction rd. Knobs: MAX_STEPS, SURFACE_EPSILON (relative: a hit is map < ε·t) and FAR_LIMIT.
   A march that continues a path (a reflected ray) #defines MARCH_TRAVELLED, the path's length before ro:
   its hit test is then the band of the whole path, ε·(travelled + t) */
#include "march.glsl"

#ifndef MARCH_TRAVELLED
#define MARCH_TRAVELLED 0.0
#endif

March raymarch(vec3 ro, vec3 rd) {
    float t = 0.0;
    if (!marchDirectionIsUsable(dot(rd, rd))) return March(0.0, 0, MARCH_MISS);
    for (int i = 0; i < MAX_STEPS; i++) {
        float d = map(ro + t * rd) / MAP_LIPSCHITZ;
        if (!marchValueIsFinite(d)) return March(t, i + 1, MARCH_MISS);
        if (marchReachedSurface(d, MARCH_TRAVELLED + t)) return March(marchSurfaceDepth(t, d), i + 1, MARCH_HIT);
        t += d;
        if (t > FAR_LIMIT) return March(t, i + 1, MARCH_MISS);
    }
    return March(t, MAX_STEPS, MARCH_OUT_OF_STEPS);
}
