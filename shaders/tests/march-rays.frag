#version 300 es
// shaders/tests/march-rays.frag — the numerics suite and the benchmark (tests/pages/march-rays.ts):
// one ray per texel, read from two float textures, marched by the library's marcher chosen by
// MARCHER, with (t, steps, status) written to a float target. Twin: lib/scenes/march-rays.ts.
precision highp float;
precision highp sampler2D;
#include "../fields/referenceScenes.glsl"

#ifndef MARCHER
#define MARCHER 0
#endif
#ifndef OMEGA
#define OMEGA 1.2
#endif

uniform sampler2D u_origins;
uniform sampler2D u_directions;
out vec4 fragColor;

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
