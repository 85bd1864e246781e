// shaders/march/raymarchOverRelaxed.glsl — over-relaxed sphere tracing (Keinert et al. 2014), an
// option beside raymarch(). Twin: raymarchOverRelaxed in lib/march-relaxed.ts.
/* use: March raymarchOverRelaxed(vec3 ro, vec3 rd, float omega) — step ω·f with ω in [1, 2); a gap between two
   consecutive spheres returns to t_prev + f_prev and goes on with ω = 1. The same knobs and statuses as raymarch() */
#include "march.glsl"

March raymarchOverRelaxed(vec3 ro, vec3 rd, float omega) {
    float t = 0.0;
    float tPrev = 0.0;
    float dPrev = 0.0;
    float step = 0.0;
    omega = clamp(omega, 1.0, 1.99);
    float lengthSquared = dot(rd, rd);
    if (!(lengthSquared > 0.0 && marchValueIsFinite(lengthSquared))) return March(0.0, 0, MARCH_MISS);
    for (int i = 0; i < MAX_STEPS; i++) {
        float d = map(ro + t * rd) / MAP_LIPSCHITZ;
        if (!marchValueIsFinite(d)) return March(t, i + 1, MARCH_MISS);
        // Only a relaxed step (longer than f_prev) can leave a gap between the two spheres.
        if (step > dPrev && (d < 0.0 || step > dPrev + abs(d))) {
            omega = 1.0;
            step = dPrev;
            t = tPrev + dPrev;
            continue;
        }
        if (d <= max(SURFACE_EPSILON, FLOAT32_RESOLUTION) * t) return March(t, i + 1, MARCH_HIT);
        // t + d is known to be clear, so a relaxed step may not carry the ray past the far limit.
        if (t + d > FAR_LIMIT) return March(t + d, i + 1, MARCH_MISS);
        tPrev = t;
        dPrev = d;
        step = omega * d;
        t += step;
    }
    return March(tPrev + dPrev, MAX_STEPS, MARCH_OUT_OF_STEPS);
}
