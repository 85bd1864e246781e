// shaders/playground/render.glsl — the playground's compact renderer, and its Shadertoy export's:
// march the reader's map(), then a Lambert sun with a soft shadow, sky light with ambient
// occlusion, fog and gamma. Linked after the reader's code, which defines float map(vec3 p).
/* use: vec3 playgroundPixel(vec2 fragCoord, vec2 resolution, vec3 eye, vec3 target) — the display colour
   of one pixel seen by a pinhole camera at eye looking at target; vec3 playgroundRay(…) — that pixel's unit ray */
#include "../march/raymarch.glsl"
#include "../camera/pinholeRay.glsl"
#include "../light/calcNormal.glsl"
#include "../light/softShadow.glsl"
#include "../light/ambientOcclusion.glsl"

const float PLAYGROUND_FOCAL = 1.8;
const vec3 PLAYGROUND_SUN = normalize(vec3(-0.5, 0.8, 0.35));

vec3 playgroundSky(vec3 rd) {
    return mix(vec3(0.16, 0.17, 0.2), vec3(0.05, 0.07, 0.12), smoothstep(-0.2, 0.6, rd.y));
}

vec3 playgroundRay(vec2 fragCoord, vec2 resolution, vec3 eye, vec3 target) {
    vec2 uv = (2.0 * fragCoord - resolution) / min(resolution.x, resolution.y);
    return pinholeRay(target - eye, uv, PLAYGROUND_FOCAL);
}

vec3 playgroundPixel(vec2 fragCoord, vec2 resolution, vec3 eye, vec3 target) {
    vec3 rd = playgroundRay(fragCoord, resolution, eye, target);
    vec3 sky = playgroundSky(rd);
    March m = raymarch(eye, rd);
    vec3 color = sky;
    if (m.status == MARCH_HIT) {
        vec3 p = eye + m.t * rd;
        vec3 n = calcNormal(p, m.t);
        // Secondary rays start a little above the surface, so they do not find the point they leave.
        vec3 lifted = p + 2e-3 * (1.0 + m.t) * n;
        float sun = max(dot(n, PLAYGROUND_SUN), 0.0);
        if (sun > 0.0) sun *= softShadow(lifted, PLAYGROUND_SUN, 0.02, 8.0, 12.0);
        float open = ambientOcclusion(p, n);
        vec3 albedo = vec3(0.72, 0.66, 0.58);
        color = albedo * (vec3(1.0, 0.9, 0.75) * 1.2 * sun + vec3(0.3, 0.38, 0.55) * (0.6 + 0.4 * n.y) * open);
        // Fog: far surfaces sink into the sky before the march gives up at the far limit.
        color = mix(sky, color, exp(-0.002 * m.t * m.t));
    }
    return pow(color, vec3(1.0 / 2.2));
}
