// shaders/fields/heroMaterials.glsl — the colour each of the hero's surfaces wears, for the
// renderer's materials stage (shaders/render/heroShading.glsl).
/* use: vec3 albedo(vec3 p) — each shape its own colour, blended where they melt; the floor shows the
   shapes' distance field as faint contour rings. Needs heroField.glsl and pixelAngle */
vec3 albedo(vec3 p) {
    if (onFloor(p)) {
        float d = shapes(p);
        float ring = 1.0 - smoothstep(0.0, 0.05, abs(fract(d / 0.16 + 0.5) - 0.5));
        // Fade the rings before they get thinner than a pixel, where they would shimmer: a pixel
        // covers about pixelAngle·r²/height of floor at distance r from an eye at that height.
        float r = length(p - EYE);
        float footprint = pixelAngle * r * r / (EYE.y + FLOOR_HEIGHT);
        ring *= exp(-2.0 * d) * (1.0 - smoothstep(0.035, 0.07, footprint));
        return vec3(0.018, 0.020, 0.028) + vec3(0.30, 0.14, 0.05) * ring;
    }
    vec3 d = shapeDistances(p);
    vec3 weight = exp(-12.0 * (d - min(d.x, min(d.y, d.z))));
    vec3 color = mat3(vec3(0.95, 0.42, 0.20), vec3(0.92, 0.80, 0.62), vec3(0.25, 0.50, 0.95)) * weight;
    return color / (weight.x + weight.y + weight.z);
}
