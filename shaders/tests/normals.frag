#version 300 es
// shaders/tests/normals.frag — the normals benchmark (tests/pages/normals.ts): one surface point per
// texel, read from a float texture, and the unit normal the chosen estimator gives there with offset
// u_h, written to a float target. Tetrahedral by default; NORMAL_FORWARD or NORMAL_CENTRAL instead.
precision highp float;
precision highp sampler2D;
#include "../fields/referenceScenes.glsl"

uniform sampler2D u_points;
uniform float u_h;
out vec4 fragColor;

#ifdef NORMAL_FORWARD
#include "../light/calcNormalForward.glsl"
#define NORMAL calcNormalForward
#endif
#ifdef NORMAL_CENTRAL
#include "../light/calcNormalCentral.glsl"
#define NORMAL calcNormalCentral
#endif
#ifndef NORMAL
#include "../light/calcNormalTetrahedral.glsl"
#define NORMAL calcNormalTetrahedral
#endif

void main() {
    vec3 p = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0).xyz;
    fragColor = vec4(NORMAL(p, u_h), 0.0);
}
