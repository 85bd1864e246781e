// shaders/march/raymarchAutoRelaxed.glsl — automatic step-size relaxation (Bán & Valasek 2023), an
// option beside raymarch(). Twin: raymarchAutoRelaxed in lib/march-relaxed.ts.
/* use: March raymarchAutoRelaxed(vec3 ro, vec3 rd) — step f·2/(1 − m), m the field's slope along the ray averaged
   with weight β = 0.3; a gap between two consecutive spheres returns to t_prev + f_prev. Knobs and statuses as raymarch() */
#include "march.glsl"

const float AUTO_RELAXATION_BETA = 0.3;

March raymarchAutoRelaxed(vec3 ro, vec3 rd) {
    float slope = -1.0;
    float t = 0.0;
    float tPrev = 0.0;
    float dPrev = 0.0;
    float step = 0.0;
    if (!marchDirectionIsUsable(dot(rd, rd))) return March(0.0, 0, MARCH_MISS);
    for (int i = 0; i < MAX_STEPS; i++) {
        float d = map(ro + t * rd) / MAP_LIPSCHITZ;
        // Retreat before judging d: a relaxed step that lands where the field breaks down backs up.
        if (marchStepLeftGap(step, dPrev, d)) {
            slope = -1.0;
            step = dPrev;
            t = tPrev + dPrev;
            continue;
        }
        if (!marchValueIsFinite(d)) return March(t, i + 1, MARCH_MISS);
        if (i > 0) slope += AUTO_RELAXATION_BETA * ((d - dPrev) / step - slope);
        if (marchReachedSurface(d, t)) return March(marchSurfaceDepth(t, d), i + 1, MARCH_HIT);
        if (t + d > FAR_LIMIT) return March(t + d, i + 1, MARCH_MISS);
        // m → 1 (the field growing as fast as it can) asks for an unbounded step: cap it at the far limit.
        float omega = max(1.0, 2.0 / max(1.0 - slope, 1e-6));
        tPrev = t;
        dPrev = d;
        step = min(omega * d, FAR_LIMIT - t);
        t += step;
    }
    return March(tPrev + dPrev, MAX_STEPS, MARCH_OUT_OF_STEPS);
}
