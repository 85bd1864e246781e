// shaders/playground/fieldCheck.glsl — the playground's field check: how fast the reader's map()
// changes over the part of space the picture shows, by central differences at points along each
// pixel's ray between the eye and the surface (or the check's reach, when the ray misses).
/* use: vec4 playgroundFieldCheck(vec2 fragCoord, vec2 resolution, vec3 eye, vec3 target) — the largest
   finite |∇f| seen along this pixel's ray, the distance along it of the first point where the field is
   not a finite number (−1 where none is), map() at the eye, and 2 on a hit, 1 on a miss */
const float FIELD_CHECK_REACH = 12.0;
const int FIELD_CHECK_POINTS = 12;

float fieldSlope(vec3 p, float h) {
    vec2 e = vec2(h, 0.0);
    vec3 g = vec3(map(p + e.xyy) - map(p - e.xyy), map(p + e.yxy) - map(p - e.yxy), map(p + e.yyx) - map(p - e.yyx));
    return length(g) / (2.0 * h);
}

vec4 playgroundFieldCheck(vec2 fragCoord, vec2 resolution, vec3 eye, vec3 target) {
    vec3 rd = playgroundRay(fragCoord, resolution, eye, target);
    March m = raymarch(eye, rd);
    bool hit = m.status == MARCH_HIT;
    float end = min(hit ? m.t : FIELD_CHECK_REACH, FIELD_CHECK_REACH);
    float most = 0.0;
    float broken = -1.0;
    for (int i = 0; i < FIELD_CHECK_POINTS; i++) {
        // Points spread from the eye to the end, the last one just short of the surface.
        float t = end * (float(i) + 0.5) / float(FIELD_CHECK_POINTS);
        vec3 p = eye + t * rd;
        if (!marchValueIsFinite(map(p))) {
            if (broken < 0.0) broken = t;
            continue;
        }
        // Just beside a region where the field breaks down the slope is not finite either: not measured.
        float slope = fieldSlope(p, 1e-3 * (1.0 + t));
        if (marchValueIsFinite(slope)) most = max(most, slope);
    }
    return vec4(most, broken, map(eye), hit ? 2.0 : 1.0);
}
