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
    if (!marchDirectionIsUsable(dot(rd, rd))) return March(0.0, 0, MARCH_MISS);
    for (int i = 0; i < MAX_STEPS; i++) {
        float d = map(ro + t * rd) / MAP_LIPSCHITZ;
        // Retreat before judging d: a relaxed step that lands where the field breaks down backs up.
        if (marchStepLeftGap(step, dPrev, d)) {
            omega = 1.0;
            step = dPrev;
            t = tPrev + dPrev;
            continue;
        }
        if (!marchValueIsFinite(d)) return March(t, i + 1, MARCH_MISS);
        if (marchReachedSurface(d, t)) return March(marchSurfaceDepth(t, d), i + 1, MARCH_HIT);
        // t + d is known to be clear, so a relaxed step may not carry the ray past the far limit.
        if (t + d > FAR_LIMIT) return March(t + d, i + 1, MARCH_MISS);
        tPrev = t;
        dPrev = d;
        step = omega * d;
        t += step;
    }
    return March(tPrev + dPrev, MAX_STEPS, MARCH_OUT_OF_STEPS);
}
