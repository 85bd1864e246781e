// shaders/render/toneMap.glsl — Level 4, stage "tone map": a soft shoulder for light brighter than the display.
/* use: vec3 toneMap(vec3 linear) — 1 − e^(−1.2·x): near 1.2·x for dim light, bending toward 1 for the
   bright sun, where a plain clip would flatten every lit surface to white */
vec3 toneMap(vec3 linear) {
    return 1.0 - exp(-1.2 * linear);
}
