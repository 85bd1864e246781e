// shaders/light/softShadow.glsl — Level 4: what stands between a point and the light.
/* use: float softShadow(vec3 ro, vec3 rd, float tmin, float tmax, float k) — march map() from ro toward
   the light along unit rd over [tmin, tmax]: 1 in the open, 0 when blocked, between in the penumbra (larger k, harder edge). Steps: SHADOW_STEPS (48 unless defined) */
#ifndef SHADOW_STEPS
#define SHADOW_STEPS 48
#endif

float softShadow(vec3 ro, vec3 rd, float tmin, float tmax, float k) {
    float light = 1.0;
    float t = tmin;
    for (int i = 0; i < SHADOW_STEPS; i++) {
        float d = map(ro + t * rd);
        // The closest miss so far, as an angle seen from ro: a ray that grazes an occluder darkens.
        light = min(light, k * d / t);
        if (light <= 0.0) return 0.0;
        // At least a small stride, so a grazing ray cannot spend every step in one place; at most
        // a large one, so a thin occluder off to the side is still noticed.
        t += clamp(d, 0.02, 0.4);
        if (t > tmax) break;
    }
    return light * light * (3.0 - 2.0 * light);
}
