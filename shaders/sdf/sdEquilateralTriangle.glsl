// shaders/sdf/sdEquilateralTriangle.glsl — Level 1: a triangle, folded onto one edge by symmetry.
/* exact, L = 1. use: float sdEquilateralTriangle(vec2 p, float r) — distance to an equilateral
   triangle centred at the origin, pointing up, with half side length r */
float sdEquilateralTriangle(vec2 p, float r) {
    const float k = 1.7320508; // sqrt(3)
    p.x = abs(p.x) - r;
    p.y = p.y + r / k;
    if (p.x + k * p.y > 0.0) p = vec2(p.x - k * p.y, -k * p.x - p.y) / 2.0;
    p.x -= clamp(p.x, -2.0 * r, 0.0);
    return -length(p) * sign(p.y);
}
