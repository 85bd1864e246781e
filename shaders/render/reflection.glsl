// shaders/render/reflection.glsl — Level 4, stage "reflection" (its lesson is Level 5's): one more march.
/* use: vec3 reflection(vec3 p, vec3 n, vec3 rd, float t) — the light a hit p (normal n, reached along rd
   at distance t) mirrors toward the eye: a second march along the reflected ray, lit without shadows */
vec3 reflection(vec3 p, vec3 n, vec3 rd, float t) {
    vec3 rr = reflect(rd, n);
    vec3 ro2 = p + surfaceOffset(t) * n;
    vec3 mirrored = background(rr);
    bool isFloor = onFloor(p);
    // From the floor the mirrored ray rises, so it can only meet the shapes: if it passes wide of
    // their bounding sphere it sees the sky, and the march can be skipped.
    vec3 toGroup = GROUP_CENTRE - ro2;
    bool canHit = !isFloor || length(toGroup - max(dot(toGroup, rr), 0.0) * rr) < GROUP_RADIUS;
    if (canHit) {
        COST_STAGE(0);
        March r = raymarch(ro2, rr);
        if (r.status == MARCH_HIT) {
            vec3 q = ro2 + r.t * rr;
            COST_STAGE(1);
            vec3 nq = calcNormal(q, t + r.t);
            mirrored = fog(light(q, nq, rr, t + r.t, false), rr, r.t);
        }
    }
    float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, -rd), 0.0), 5.0);
    return mirrored * fresnel * (isFloor ? 0.9 : 0.6);
}
