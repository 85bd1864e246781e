// shaders/fields/referenceScenes.glsl — the numerics suite's and the benchmark's scenes, chosen by SCENE.
/* use: float map(vec3 p) — SCENE 1 sphere, 2 sphere over the ground y = −u_height, 3 torus, 4 ellipsoid,
   5 plane, 6 a plate of half-thickness u_tube whose field is stretched ×3 (L = 3, the field a scene gets
   wrong), 7 scene 2 where x ≤ 0.3 and NaN beyond (a field that breaks down part of the way); the
   shapes' sizes are uniforms. Twin: sceneMap in lib/scenes/march-rays.ts */
#include "../sdf/sdSphere.glsl"
#include "../sdf/sdPlane.glsl"
#include "../sdf/sdTorus.glsl"
#include "../sdf/sdEllipsoid.glsl"

#ifndef SCENE
#define SCENE 1
#endif

uniform vec3 u_centre;
uniform float u_radius;
uniform float u_ring;
uniform float u_tube;
uniform vec3 u_axes;
uniform vec3 u_normal;
uniform float u_height;

float map(vec3 p) {
#if SCENE == 1
    return sdSphere(p - u_centre, u_radius);
#elif SCENE == 2
    return min(sdSphere(p - u_centre, u_radius), sdPlane(p, vec3(0.0, 1.0, 0.0), u_height));
#elif SCENE == 3
    return sdTorus(p, u_ring, u_tube);
#elif SCENE == 4
    return sdEllipsoid(p, u_axes);
#elif SCENE == 5
    return sdPlane(p, u_normal, u_height);
#elif SCENE == 6
    return 3.0 * (abs(p.y) - u_tube);
#else
    return p.x > 0.3 ? uintBitsToFloat(0x7fc00000u) : min(sdSphere(p - u_centre, u_radius), sdPlane(p, vec3(0.0, 1.0, 0.0), u_height));
#endif
}
