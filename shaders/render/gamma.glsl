// shaders/render/gamma.glsl — Level 4: from linear light to the numbers a display expects, at every stage.
/* use: vec3 gammaEncode(vec3 linear) — linear light clipped to [0, 1], then the gamma of 1/2.2 that
   turns it into the sRGB-like values a screen shows */
vec3 gammaEncode(vec3 linear) {
    return pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2));
}
