#version 300 es
// shaders/scenes/smooth-union.frag — widgets/smooth-union.ts (levels/2-algebra.html): two circles
// joined by min on the left (a crease) and by the smooth minimum with blend radius k on the right.
// Twin: lib/scenes/smooth-union.ts.
precision highp float;
#include "../common/planePoint.glsl"
#include "../sdf/sdCircle.glsl"
#include "../ops/opUnion.glsl"
#include "../ops/opSmoothUnion.glsl"
#include "../color/distanceColor.glsl"
#include "../draw/drawLine.glsl"

uniform vec2 u_resolution;
uniform float u_k;
out vec4 fragColor;

const float HALF_HEIGHT = 1.0;

float circleLeft(vec2 p) { return sdCircle(p - vec2(-0.3, -0.05), 0.45); }
float circleRight(vec2 p) { return sdCircle(p - vec2(0.4, 0.12), 0.32); }

void main() {
    // Each panel is half the canvas: the crease on the left, the blend on the right.
    float half_ = 0.5 * u_resolution.x;
    int panel = gl_FragCoord.x < half_ ? 0 : 1;
    vec2 p = planePoint(gl_FragCoord.xy - vec2(float(panel) * half_, 0.0), vec2(half_, u_resolution.y), HALF_HEIGHT);
    float pixel = 2.0 * HALF_HEIGHT / u_resolution.y;
    float a = circleLeft(p), b = circleRight(p);
    float d = panel == 0 ? opUnion(a, b) : opSmoothUnion(a, b, u_k);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, float(panel), 0.0, 1.0);
#else
    vec3 color = distanceColor(d, pixel);
    vec4 ghost = vec4(1.0, 1.0, 1.0, 0.35);
    color = drawLine(color, ghost, abs(a), 0.5 * pixel, pixel);
    color = drawLine(color, ghost, abs(b), 0.5 * pixel, pixel);
    if (abs(gl_FragCoord.x - half_) < 1.0) color = vec3(0.16, 0.18, 0.22); // the seam between the panels
    fragColor = vec4(color, 1.0);
#endif
}
