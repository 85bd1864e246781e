// shaders/render/hardShadow.glsl — Level 4, stage "hard shadow": is anything between a point and the light?
/* use: float hardShadow(vec3 ro, vec3 rd, float tmin, float tmax, float travelled) — march map() from ro
   toward the light along unit rd: 0 if it meets a surface before tmax, 1 if it gets through. Its hit test
   is the camera's, marchReachedSurface(), over the whole path: travelled, the camera's distance to the
   point it leaves, plus t. Steps: SHADOW_STEPS */
float hardShadow(vec3 ro, vec3 rd, float tmin, float tmax, float travelled) {
    float t = tmin;
    for (int i = 0; i < SHADOW_STEPS; i++) {
        float d = map(ro + t * rd);
        if (marchReachedSurface(d, travelled + t)) return 0.0;
        t += d;
        if (t > tmax) break;
    }
    return 1.0;
}
