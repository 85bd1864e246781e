// shaders/fields/heroMirror.glsl — how the hero's surfaces mirror, for the renderer's reflection
// stage (shaders/render/reflection.glsl).
/* use: bool mirrorAt(vec3 p, vec3 ro, vec3 rr, out float share) — the share of the mirrored light a hit p
   adds, and whether its reflected ray from ro along rr can meet anything (false: it sees only sky) */
bool mirrorAt(vec3 p, vec3 ro, vec3 rr, out float share) {
    bool isFloor = onFloor(p);
    share = isFloor ? 0.9 : 0.6;
    // From the floor the mirrored ray rises, so it can only meet the shapes: if it passes wide of
    // their bounding sphere it sees the sky, and the march can be skipped.
    vec3 toGroup = GROUP_CENTRE - ro;
    return !isFloor || length(toGroup - max(dot(toGroup, rr), 0.0) * rr) < GROUP_RADIUS;
}
