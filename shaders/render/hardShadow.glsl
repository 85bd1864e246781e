// shaders/render/hardShadow.glsl — Level 4, stage "hard shadow": is anything between a point and the light?
/* use: float hardShadow(vec3 ro, vec3 rd, float tmin, float tmax) — march map() from ro toward the
   light along unit rd: 0 if it meets a surface before tmax, 1 if it gets through. Steps: SHADOW_STEPS */
float hardShadow(vec3 ro, vec3 rd, float tmin, float tmax) {
    float t = tmin;
    for (int i = 0; i < SHADOW_STEPS; i++) {
        float d = map(ro + t * rd);
        if (d < 1e-3 * t) return 0.0;
        t += d;
        if (t > tmax) break;
    }
    return 1.0;
}
