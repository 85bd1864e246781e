// shaders/light/softShadowImproved.glsl — Level 4: the soft shadow with the improved penumbra.
/* use: float softShadowImproved(vec3 ro, vec3 rd, float tmin, float tmax, float k) — as softShadow, but
   the closest miss is estimated between two samples (after Aaltonen 2018), which removes the classic one's banding */
#ifndef SHADOW_STEPS
#define SHADOW_STEPS 48
#endif

float softShadowImproved(vec3 ro, vec3 rd, float tmin, float tmax, float k) {
    float light = 1.0;
    float t = tmin;
    float previous = -1.0; // the field at the sample before: none yet
    float stride = 0.0;    // how far back that sample lies
    for (int i = 0; i < SHADOW_STEPS; i++) {
        float d = map(ro + t * rd);
        // The spheres of this sample and the last meet in a circle; where it crosses between them,
        // its radius is the closest the ray can have come to an occluder, y back from here.
        float closest = d;
        float along = t;
        if (previous > 0.0) {
            float y = (stride * stride + d * d - previous * previous) / (2.0 * stride);
            if (y > 0.0 && y < min(d, stride)) {
                closest = sqrt(d * d - y * y);
                along = t - y;
            }
        }
        light = min(light, k * closest / along);
        if (light <= 0.0) return 0.0;
        previous = d;
        stride = clamp(d, 0.02, 0.4);
        t += stride;
        if (t > tmax) break;
    }
    return light * light * (3.0 - 2.0 * light);
}
