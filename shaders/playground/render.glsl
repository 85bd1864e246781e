// shaders/playground/render.glsl — the playground's picture: the reader's map() drawn by Level 4's
// renderer (shaders/render/heroShading.glsl) with the stages the reader switches on, seen by an
// orbit camera. Linked after the reader's code, which defines float map(vec3 p) and may define
// vec3 albedo(vec3 p).
/* use: vec3 playgroundPixel(vec2 fragCoord, vec2 resolution, vec3 eye, vec3 target) — the display colour
   of one pixel seen by a pinhole camera at eye looking at target (COST_VIEW: every evaluation it asked
   of map(), on the step-cost colour map); vec3 playgroundRay(…) — that pixel's unit ray */
#include "../camera/pinholeRay.glsl"
#include "../render/costCount.glsl"

const float PLAYGROUND_FOCAL = 1.8;

// The reader's scene may reach further than the hero's shapes: the sun ray is followed further, and
// the fog starts just behind the point the camera looks at, wherever the reader has put it.
#define SHADOW_TMAX 12.0
float playgroundFogStart = 3.5;
#define FOG_START playgroundFogStart

// The reader's surfaces, for the materials and reflection stages: their own albedo(p) where their
// code defines one (READER_ALBEDO), else one warm clay; either mirrors a little of what it faces
// wherever it is (the playground knows no bound to skip the march with).
#if defined(STAGE_MATERIALS) && !defined(READER_ALBEDO)
vec3 albedo(vec3 p) {
    return vec3(0.72, 0.66, 0.58);
}
#endif
#ifdef STAGE_REFLECTION
bool mirrorAt(vec3 p, vec3 ro, vec3 rr, out float share) {
    share = 0.6;
    return true;
}
#endif

#include "../render/heroShading.glsl"

vec3 playgroundRay(vec2 fragCoord, vec2 resolution, vec3 eye, vec3 target) {
    vec2 uv = (2.0 * fragCoord - resolution) / min(resolution.x, resolution.y);
    return pinholeRay(target - eye, uv, PLAYGROUND_FOCAL);
}

vec3 playgroundPixel(vec2 fragCoord, vec2 resolution, vec3 eye, vec3 target) {
    playgroundFogStart = distance(eye, target) + 0.3;
    vec3 color = render(eye, playgroundRay(fragCoord, resolution, eye, target));
#ifdef COST_VIEW
    return costViewColor();
#else
    return finish(color);
#endif
}
