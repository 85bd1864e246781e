// shaders/render/reflection.glsl — Level 4, stage "reflection" (its lesson is Level 5's): one more march.
/* use: vec3 reflection(vec3 p, vec3 n, vec3 rd, float t) — the light a hit p (normal n, reached along rd
   at distance t) mirrors toward the eye: a second march along the reflected ray, lit without shadows.
   Asks the scene's mirrorAt() how much p mirrors and whether the march can be skipped */
vec3 reflection(vec3 p, vec3 n, vec3 rd, float t) {
    vec3 rr = reflect(rd, n);
    vec3 ro2 = p + surfaceOffset(t) * n;
    vec3 mirrored = background(rr);
    float share;
    if (mirrorAt(p, ro2, rr, share)) {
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
    return mirrored * fresnel * share;
}
