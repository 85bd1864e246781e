// shaders/sdf/sdEllipse.glsl — Level 1: the cheap ellipse, a bound rather than a distance.
/* bound, L = 1. use: float sdEllipse(vec2 p, vec2 radii) — zero on the ellipse with these semi-axes,
   never more than the true distance; exact only on the ends of the shorter axis */
float sdEllipse(vec2 p, vec2 radii) {
    // The circle field in a squashed space, scaled back by the smaller radius so it cannot overstate.
    return (length(p / radii) - 1.0) * min(radii.x, radii.y);
}
