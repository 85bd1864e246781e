#version 300 es
// shaders/scenes/field-views.frag — widgets/field-views.ts (levels/1-distance.html): one field of a
// choice of shapes, painted in sign colours, contour stripes or a grey ramp (PAINT_STRIPES,
// PAINT_GREY). Twin: lib/scenes/field-views.ts.
precision highp float;
#include "../common/planePoint.glsl"
#include "../sdf/sdCircle.glsl"
#include "../sdf/sdBox2.glsl"
#include "../sdf/sdSegment.glsl"
#include "../sdf/sdEquilateralTriangle.glsl"
#include "../sdf/sdEllipse.glsl"

uniform vec2 u_resolution;
uniform int u_shape; // the order of SHAPES in the twin
out vec4 fragColor;

const float HALF_HEIGHT = 1.2;

float map(vec2 p) {
    if (u_shape == 1) return sdBox2(p, vec2(0.9, 0.55));
    if (u_shape == 2) return sdSegment(p, vec2(-0.8, -0.4), vec2(0.8, 0.4)) - 0.15;
    if (u_shape == 3) return sdEquilateralTriangle(p, 0.85);
    if (u_shape == 4) return sdEllipse(p, vec2(1.1, 0.5));
    return sdCircle(p, 0.8);
}

#ifdef PAINT_STRIPES
#include "../color/stripeColor.glsl"
vec3 paint(float d, float pixel) { return stripeColor(d, pixel); }
#endif
#ifdef PAINT_GREY
#include "../color/greyRamp.glsl"
vec3 paint(float d, float pixel) { return greyRamp(d); }
#endif
#ifndef PAINT_STRIPES
#ifndef PAINT_GREY
#include "../color/distanceColor.glsl"
vec3 paint(float d, float pixel) { return distanceColor(d, pixel); }
#endif
#endif

void main() {
    vec2 p = planePoint(gl_FragCoord.xy, u_resolution, HALF_HEIGHT);
    float d = map(p);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, 0.0, 0.0, 1.0);
#else
    fragColor = vec4(paint(d, 2.0 * HALF_HEIGHT / u_resolution.y), 1.0);
#endif
}
