// shaders/ops/opSubtraction.glsl — Level 2: a bite out of a shape.
/* bound, L = 1. use: float opSubtraction(float a, float b) — shape b with shape a cut away; exact inside the result
   when a and b are exact, too small outside it */
float opSubtraction(float a, float b) {
    return max(-a, b);
}
