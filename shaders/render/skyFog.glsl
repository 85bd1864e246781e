// shaders/render/skyFog.glsl — Level 4, stage "sky and fog": what a ray sees when it meets nothing,
// and how far things sink into it.
/* use: vec3 background(vec3 rd) — the sky along unit rd, a glow toward SUN_DIRECTION;
   vec3 fog(vec3 color, vec3 rd, float t) — color seen through t of haze, which starts at FOG_START */
vec3 background(vec3 rd) {
    vec3 horizon = vec3(0.020, 0.013, 0.016);
    vec3 zenith = vec3(0.004, 0.005, 0.009);
    vec3 color = mix(horizon, zenith, smoothstep(-0.1, 0.25, rd.y));
    return color + vec3(0.25, 0.13, 0.05) * pow(max(dot(rd, SUN_DIRECTION), 0.0), 6.0) * 0.12;
}

#ifndef FOG_START
#define FOG_START 3.5 // just behind the hero's shapes
#endif

// Fog: clear around the shapes, then far things sink into the background well before the march
// gives up on the grazing floor at the horizon.
vec3 fog(vec3 color, vec3 rd, float t) {
    float haze = max(t - FOG_START, 0.0);
    return mix(background(rd), color, exp(-0.07 * haze * haze));
}
