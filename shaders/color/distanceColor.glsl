// shaders/color/distanceColor.glsl — Level 1's distance picture, used wherever a field is painted.
/* use: vec3 distanceColor(float d, float pixel) — inside (d < 0) cold blue, outside warm orange,
   darker toward the surface, thin contours every 0.1, the zero level set bright; pixel = one pixel in field units */
vec3 distanceColor(float d, float pixel) {
    vec3 color = d < 0.0 ? vec3(0.32, 0.62, 0.98) : vec3(0.98, 0.62, 0.28);
    color *= 0.35 + 0.65 * (1.0 - exp(-4.0 * abs(d)));
    // Contour lines: distance to the nearest multiple of 0.1, drawn about one pixel wide.
    float contour = abs(fract(d / 0.1 + 0.5) - 0.5) * 0.1;
    color *= mix(0.55, 1.0, smoothstep(0.0, 1.2 * pixel, contour));
    return mix(color, vec3(1.0), 1.0 - smoothstep(0.5 * pixel, 2.0 * pixel, abs(d)));
}
