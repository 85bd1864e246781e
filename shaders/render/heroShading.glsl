// shaders/render/heroShading.glsl — the landing hero's renderer, stage by stage: Level 4 switches the
// stages on in order (STAGE_* defines) and the hero is every stage on. Each stage's lines stand in its
// #ifdef, and its functions in its own file, so a stage that is off is absent from the program.
/* use: vec3 render(vec3 ro, vec3 rd) — the colour seen along unit rd from ro, in linear light;
   vec3 finish(vec3 color) — what the display is given (gamma-encoded, tone-mapped once that stage is on). Needs a scene placed before it: float map(vec3 p)
   counting its evaluations (costCount.glsl), and for the materials and reflection stages its surfaces'
   albedo(p) and mirrorAt(…) (as shaders/fields/heroMaterials.glsl and heroMirror.glsl give them). A scene may #define SHADOW_TMAX,
   the distance past which the sun ray meets nothing, and FOG_START (skyFog.glsl) */

// A stage needs the ones beneath it.
#ifdef STAGE_SOFT_SHADOW
#ifndef STAGE_HARD_SHADOW
#define STAGE_HARD_SHADOW
#endif
#endif
#ifdef STAGE_HARD_SHADOW
#ifndef STAGE_LAMBERT
#define STAGE_LAMBERT
#endif
#endif
#ifdef STAGE_OCCLUSION
#ifndef STAGE_LAMBERT
#define STAGE_LAMBERT
#endif
#endif
#ifdef STAGE_MATERIALS
#ifndef STAGE_LAMBERT
#define STAGE_LAMBERT
#endif
#endif
#ifdef STAGE_REFLECTION
#ifndef STAGE_LAMBERT
#define STAGE_LAMBERT
#endif
#endif
#ifdef STAGE_LAMBERT
#ifndef STAGE_NORMALS
#define STAGE_NORMALS
#endif
#endif

#include "../march/raymarch.glsl"
#include "../light/calcNormal.glsl"

const vec3 SUN_DIRECTION = normalize(vec3(-0.55, 0.72, 0.42));
const vec3 SUN = vec3(1.0, 0.72, 0.45) * 2.6;             // warm key light
const vec3 SKY = vec3(0.30, 0.45, 0.80) * 0.55;           // cool fill from above
const float SHADOW_TMIN = 0.02;
#ifndef SHADOW_TMAX
#define SHADOW_TMAX 4.0 // past this the hero's sun ray is above every shape
#endif
#ifndef SHADOW_STEPS
#define SHADOW_STEPS 48
#endif
#ifndef SHADOW_K
#define SHADOW_K 10.0
#endif
#ifndef SHADOW_OFFSET
#define SHADOW_OFFSET 1.0
#endif

// How far above a hit a secondary ray starts, so it does not find the surface it leaves.
float surfaceOffset(float t) {
    return 2e-3 * (1.0 + t);
}

#ifdef STAGE_SKY_FOG
#include "skyFog.glsl"
#else
vec3 background(vec3 rd) { return vec3(0.0); }
vec3 fog(vec3 color, vec3 rd, float t) { return color; }
#endif

#ifdef STAGE_LAMBERT
#include "lambert.glsl"
#ifdef STAGE_MATERIALS
#include "materials.glsl"
#endif
#ifdef STAGE_HARD_SHADOW
#ifdef STAGE_SOFT_SHADOW
#ifdef PENUMBRA_IMPROVED
#include "../light/softShadowImproved.glsl"
#else
#include "../light/softShadow.glsl"
#endif
#else
#include "hardShadow.glsl"
#endif

// How much of the sun reaches p, seen at distance t: a march toward it from just above the surface.
// SHADOW_OFFSET scales both the lift along the normal and the first step toward the sun; too small,
// and the march starts inside the band ε·t where the camera's march left p, and finds its own surface.
float shadow(vec3 p, vec3 n, float t) {
    vec3 ro = p + SHADOW_OFFSET * surfaceOffset(t) * n;
    float tmin = SHADOW_OFFSET * SHADOW_TMIN;
#ifdef STAGE_SOFT_SHADOW
#ifdef PENUMBRA_IMPROVED
    return softShadowImproved(ro, SUN_DIRECTION, tmin, SHADOW_TMAX, SHADOW_K);
#else
    return softShadow(ro, SUN_DIRECTION, tmin, SHADOW_TMAX, SHADOW_K);
#endif
#else
    return hardShadow(ro, SUN_DIRECTION, tmin, SHADOW_TMAX, t);
#endif
}
#endif
#ifdef STAGE_OCCLUSION
#include "../light/ambientOcclusion.glsl"
#endif

// Sun, sky and the floor's warm bounce on a surface of colour base.
vec3 light(vec3 p, vec3 n, vec3 rd, float t, bool withShadows) {
#ifdef STAGE_MATERIALS
    vec3 base = albedo(p);
#else
    vec3 base = vec3(0.5);
#endif
    float diffuse = lambert(n, SUN_DIRECTION);
    float sunlight = diffuse;
    float openness = 1.0;
    if (withShadows) {
#ifdef STAGE_HARD_SHADOW
        COST_STAGE(2);
        if (diffuse > 0.0) sunlight *= shadow(p, n, t);
#endif
#ifdef STAGE_OCCLUSION
        COST_STAGE(3);
        openness = ambientOcclusion(p, n);
#endif
    }
    float skyLight = (0.55 + 0.45 * n.y) * openness;
    float bounce = clamp(-n.y, 0.0, 1.0) * 0.25 * openness; // warm light thrown back up by the floor
    vec3 color = base * (SUN * sunlight + SKY * skyLight + vec3(0.3, 0.2, 0.12) * bounce);
#ifdef STAGE_MATERIALS
    color += SUN * highlight(n, rd, SUN_DIRECTION) * sunlight * 0.35;
#endif
    return color;
}
#endif

#ifdef STAGE_REFLECTION
#include "reflection.glsl"
#endif

vec3 render(vec3 ro, vec3 rd) {
    COST_STAGE(0);
    March m = raymarch(ro, rd);
    if (m.status != MARCH_HIT) return background(rd);
#ifdef STAGE_NORMALS
    vec3 p = ro + m.t * rd;
    COST_STAGE(1);
    vec3 n = calcNormal(p, m.t);
#ifdef STAGE_LAMBERT
    vec3 color = light(p, n, rd, m.t, true);
#ifdef STAGE_REFLECTION
    color += reflection(p, n, rd, m.t);
#endif
    return fog(color, rd, m.t);
#else
    return fog(0.5 + 0.5 * n, rd, m.t); // the normal as a colour: x red, y green, z blue
#endif
#else
    return fog(vec3(1.0), rd, m.t); // Level 3's first light: white where the ray hits
#endif
}

#ifdef STAGE_TONE_MAP
#include "toneMap.glsl"
#endif
#include "gamma.glsl"

// The display is given gamma-encoded light at every stage, so each stage shows its own part.
vec3 finish(vec3 color) {
#ifdef STAGE_TONE_MAP
    color = toneMap(color);
#endif
    return gammaEncode(color);
}
