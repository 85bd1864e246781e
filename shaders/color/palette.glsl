// shaders/color/palette.glsl — Level 2's generative figure: a smooth cycle of colours from four vectors.
/* use: vec3 palette(float t, vec3 a, vec3 b, vec3 c, vec3 d) — a + b·cos(2π(c·t + d)), a cosine palette */
vec3 palette(float t, vec3 a, vec3 b, vec3 c, vec3 d) {
    return a + b * cos(6.2831853 * (c * t + d));
}
