#version 300 es
// shaders/tests/march-rays.frag — the numerics suite and the benchmark (tests/pages/march-rays.ts):
// one ray per texel, read from two float textures, marched by the library's marcher chosen by
// MARCHER, with (t, steps, status) written to a float target. Twin: lib/scenes/march-rays.ts.
precision highp float;
precision highp sampler2D;
#include "../sdf/sdSphere.glsl"
#include "../sdf/sdPlane.glsl"
#include "../sdf/sdTorus.glsl"
#include "../sdf/sdEllipsoid.glsl"

#ifndef SCENE
#define SCENE 1
#endif
#ifndef MARCHER
#define MARCHER 0
#endif
#ifndef OMEGA
#define OMEGA 1.2
#endif

uniform sampler2D u_origins;
uniform sampler2D u_directions;
uniform vec3 u_centre;
uniform float u_radius;
uniform float u_ring;
uniform float u_tube;
uniform vec3 u_axes;
uniform vec3 u_normal;
uniform float u_height;
out vec4 fragColor;

// 1 sphere, 2 sphere over the ground y = −u_height, 3 torus, 4 ellipsoid, 5 plane, 6 a plate of
// half-thickness u_tube whose field is stretched ×3: L = 3, the field a scene gets wrong; 7 scene 2
// where x ≤ 0.3 and NaN beyond, a field that breaks down part of the way.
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

#include "../march/raymarch.glsl"
#include "../march/raymarchOverRelaxed.glsl"
#include "../march/raymarchAutoRelaxed.glsl"

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    vec3 ro = texelFetch(u_origins, texel, 0).xyz;
    vec3 rd = texelFetch(u_directions, texel, 0).xyz;
#if MARCHER == 1
    March m = raymarchOverRelaxed(ro, rd, OMEGA);
#elif MARCHER == 2
    March m = raymarchAutoRelaxed(ro, rd);
#else
    March m = raymarch(ro, rd);
#endif
    fragColor = vec4(m.t, float(m.steps), float(m.status), 0.0);
}
