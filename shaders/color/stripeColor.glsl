// shaders/color/stripeColor.glsl — Level 1's field-views figure: the field as contour stripes.
/* use: vec3 stripeColor(float d, float pixel) — bands 0.1 wide, alternately light and dark, tinted blue
   inside and orange outside, so every band edge is a contour; pixel = one pixel in field units */
vec3 stripeColor(float d, float pixel) {
    vec3 tint = d < 0.0 ? vec3(0.55, 0.75, 1.0) : vec3(1.0, 0.8, 0.6);
    float light = mod(floor(d / 0.1), 2.0) == 0.0 ? 1.0 : 0.0;
    // Band edges are the contours; blend to mid grey across the pixel that straddles one.
    float toEdge = abs(fract(d / 0.1 + 0.5) - 0.5) * 0.1;
    light = mix(0.5, light, smoothstep(0.0, pixel, toEdge));
    return tint * mix(0.16, 0.9, light);
}
