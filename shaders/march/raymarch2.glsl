// shaders/march/raymarch2.glsl — the 2D form of raymarch(), for scenes drawn in a plane (Level 3's stepper).
/* use: March raymarch(vec2 ro, vec2 rd) — march the scene's float map(vec2 p); the same loop and
   the same three knobs as the 3D form in raymarch.glsl */
#include "march.glsl"

March raymarch(vec2 ro, vec2 rd) {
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
