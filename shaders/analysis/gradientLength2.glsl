// shaders/analysis/gradientLength2.glsl — Level 2: how steep the scene's field is, by central differences.
/* use: float gradientLength2(vec2 p, float h) — |∇map| at p, estimated from four samples h apart of the
   scene's float map(vec2 p); about 1 for a distance, above 1 where the field overstates */
float gradientLength2(vec2 p, float h) {
    vec2 dx = vec2(h, 0.0), dy = vec2(0.0, h);
    vec2 g = vec2(map(p + dx) - map(p - dx), map(p + dy) - map(p - dy));
    return length(g) / (2.0 * h);
}
