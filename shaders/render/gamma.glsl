// shaders/render/gamma.glsl — Level 4, stage "gamma": from light as computed to numbers a display expects.
/* use: vec3 displayColor(vec3 linear) — a soft shoulder for the bright sun (tone map), then the
   gamma of 1/2.2 that turns linear light into the sRGB-like values a screen shows */
vec3 displayColor(vec3 linear) {
    vec3 mapped = 1.0 - exp(-1.2 * linear);
    return pow(mapped, vec3(1.0 / 2.2));
}
