// shaders/ops/opUnion.glsl — Level 2: two shapes as one.
/* bound, L = 1. use: float opUnion(float a, float b) — both shapes; exact outside them when a and b are exact,
   too small inside where they overlap */
float opUnion(float a, float b) {
    return min(a, b);
}
