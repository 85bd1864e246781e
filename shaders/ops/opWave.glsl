// shaders/ops/opWave.glsl — Level 2: bends a shape along a sine wave, and stretches space doing it.
/* not a bound, L = (s + sqrt(s*s + 4)) / 2 with s = amplitude * frequency. use: vec2 opWave(vec2 p, float amplitude,
   float frequency) — shifts y by a sine of x; evaluate the shape there, and divide its field by L for a bound */
vec2 opWave(vec2 p, float amplitude, float frequency) {
    return vec2(p.x, p.y - amplitude * sin(frequency * p.x));
}
