#version 300 es
// shaders/scenes/lipschitz-promise.frag — widgets/lipschitz-promise.ts (levels/1-distance.html): a
// box's field with two probes, each in its yellow safety circle of radius |f|, which can touch the
// box but never cross it. Twin: lib/scenes/lipschitz-promise.ts.
precision highp float;
#include "../common/planePoint.glsl"
#include "../sdf/sdBox2.glsl"
#include "../sdf/sdSegment.glsl"
#include "../color/distanceColor.glsl"
#include "../draw/drawHandle.glsl"

uniform vec2 u_resolution;
uniform vec2 u_p;
uniform vec2 u_q;
uniform int u_ringed; // which probe is selected while the canvas has focus: 0 (p), 1 (q), or -1
out vec4 fragColor;

const float HALF_HEIGHT = 1.2;
const vec2 HALF_SIZE = vec2(0.6, 0.35);
const vec3 YELLOW = vec3(0.98, 0.84, 0.35);

float map(vec2 p) {
    return sdBox2(p, HALF_SIZE);
}

void main() {
    vec2 p = planePoint(gl_FragCoord.xy, u_resolution, HALF_HEIGHT);
    float pixel = 2.0 * HALF_HEIGHT / u_resolution.y;
    float d = map(p);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, 0.0, 0.0, 1.0);
#else
    vec3 color = distanceColor(d, pixel);
    color = drawLine(color, vec4(YELLOW, 1.0), abs(length(p - u_p) - abs(map(u_p))), pixel, pixel);
    color = drawLine(color, vec4(YELLOW, 0.7), abs(length(p - u_q) - abs(map(u_q))), 0.6 * pixel, pixel);
    color = drawLine(color, vec4(1.0, 1.0, 1.0, 0.6), sdSegment(p, u_p, u_q), 0.6 * pixel, pixel);
    color = drawHandle(color, p, u_p, pixel, u_ringed == 0);
    color = drawHandle(color, p, u_q, pixel, u_ringed == 1);
    fragColor = vec4(color, 1.0);
#endif
}
