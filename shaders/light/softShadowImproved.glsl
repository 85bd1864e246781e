// shaders/light/softShadowImproved.glsl — Level 4: the soft shadow with the improved penumbra.
/* use: float softShadowImproved(vec3 ro, vec3 rd, float tmin, float tmax, float k) — as softShadow, but
   the closest miss is estimated between two samples (Aaltonen 2018), which removes the classic one's banding */
#ifndef SHADOW_STEPS
#define SHADOW_STEPS 48
#endif

float softShadowImproved(vec3 ro, vec3 rd, float tmin, float tmax, float k) {
    float light = 1.0;
    float t = tmin;
    float previous = 1e10; // the field at the sample before: none yet
    for (int i = 0; i < SHADOW_STEPS; i++) {
        float d = map(ro + t * rd);
        // The two spheres of this sample and the last intersect in a circle: its radius is the
        // closest the ray can have come to an occluder between them, its centre how far along.
        float y = d * d / (2.0 * previous);
        float closest = sqrt(max(d * d - y * y, 0.0));
        light = min(light, k * closest / max(t - y, 1e-6));
        if (light <= 0.0) return 0.0;
        previous = d;
        t += clamp(d, 0.02, 0.4);
        if (t > tmax) break;
    }
    return light * light * (3.0 - 2.0 * light);
}
