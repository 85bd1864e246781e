// shaders/color/gradientColor.glsl — Level 2's domain tricks: paints how steep a field is.
/* use: vec3 gradientColor(float g) — g = |∇f|: blue where g ≈ 1 (a true distance), darker below 1
   (a cautious bound), orange to red above 1 (the Lipschitz promise broken) */
vec3 gradientColor(float g) {
    const vec3 BLUE = vec3(0.32, 0.62, 0.98);
    if (g > 1.02) return mix(vec3(1.0, 0.62, 0.2), vec3(1.0, 0.2, 0.12), smoothstep(1.0, 2.0, g));
    if (g < 0.98) return mix(vec3(0.12, 0.14, 0.2), BLUE, smoothstep(0.0, 1.0, g) * 0.8);
    return BLUE;
}
