// shaders/ops/opIntersection.glsl — Level 2: only what two shapes share.
/* bound, L = 1. use: float opIntersection(float a, float b) — the overlap; exact inside it when a and b are exact,
   too small outside near its corners */
float opIntersection(float a, float b) {
    return max(a, b);
}
