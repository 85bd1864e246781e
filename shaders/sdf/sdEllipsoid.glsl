// shaders/sdf/sdEllipsoid.glsl — Level 3's reference scenes: a field that is only a bound.
/* bound, L = 1. use: float sdEllipsoid(vec3 p, vec3 r) — an ellipsoid with semi-axes r: the unit sphere's field
   in p / r, scaled by the shortest semi-axis, which keeps it below the true distance and its slope at most 1 */
float sdEllipsoid(vec3 p, vec3 r) {
    return (length(p / r) - 1.0) * min(min(r.x, r.y), r.z);
}
