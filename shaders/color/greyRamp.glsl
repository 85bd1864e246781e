// shaders/color/greyRamp.glsl — Level 1's field-views figure: the number itself as a shade of grey.
/* use: vec3 greyRamp(float d) — black at d = -1.25, mid grey on the shape's boundary, white at d = 1.25 */
vec3 greyRamp(float d) {
    return vec3(clamp(0.5 + 0.4 * d, 0.0, 1.0));
}
