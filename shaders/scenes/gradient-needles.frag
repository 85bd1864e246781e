#version 300 es
// shaders/scenes/gradient-needles.frag — widgets/gradient-needles.ts (levels/4-light.html): a circle
// and a box joined by min, painted as a distance picture, under a lattice of needles along the
// gradient estimated at each needle's centre with offset h; a needle is blue where the estimate's
// length is within 5 % of 1 (as a true distance's is) and orange where it is not.
// Estimators: central differences by default, ESTIMATOR_FORWARD or ESTIMATOR_SIMPLEX instead.
// NEEDLE_READBACK writes one pixel per needle, the estimate itself, for the readout; RAW_OUTPUT
// the field at each pixel and the estimate of its needle, for the tests.
// Twin: lib/scenes/gradient-needles.ts.
precision highp float;
#include "../common/planePoint.glsl"
#include "../sdf/sdCircle.glsl"
#include "../sdf/sdBox2.glsl"
#include "../sdf/sdSegment.glsl"
#include "../ops/opUnion.glsl"
#include "../color/distanceColor.glsl"
#include "../draw/drawLine.glsl"

uniform vec2 u_resolution;
uniform float u_h;
uniform vec2 u_firstCell;  // NEEDLE_READBACK: the lattice cell of the readback's pixel (0, 0)
uniform vec2 u_ringed;     // the lattice cell of the worst needle, ringed in the picture
out vec4 fragColor;

const float HALF_HEIGHT = 1.0;
const float SPACING = 0.125;  // between needle centres, in field units

float map(vec2 p) {
    return opUnion(sdCircle(p - vec2(-0.55, 0.07), 0.5), sdBox2(p - vec2(0.58, -0.13), vec2(0.46, 0.36)));
}

#ifdef ESTIMATOR_FORWARD
#include "../analysis/gradientForward2.glsl"
#define GRADIENT gradientForward2
#endif
#ifdef ESTIMATOR_SIMPLEX
#include "../analysis/gradientSimplex2.glsl"
#define GRADIENT gradientSimplex2
#endif
#ifndef GRADIENT
#include "../analysis/gradientCentral2.glsl"
#define GRADIENT gradientCentral2
#endif

// The same expression in both passes, so the picture's needle and the readout's are one number.
vec2 cellCentre(vec2 cell) {
    return (cell + 0.5) * SPACING;
}

const vec3 TRUE_LENGTH = vec3(0.35, 0.68, 1.0);
const vec3 DEGRADED = vec3(1.0, 0.55, 0.16);

void main() {
#ifdef NEEDLE_READBACK
    fragColor = vec4(GRADIENT(cellCentre(u_firstCell + floor(gl_FragCoord.xy)), u_h), 0.0, 1.0);
#else
    vec2 p = planePoint(gl_FragCoord.xy, u_resolution, HALF_HEIGHT);
    float pixel = 2.0 * HALF_HEIGHT / u_resolution.y;
    float d = map(p);
    // The distance picture muted, so that the needles' blue and orange stand out from its own.
    vec3 field = distanceColor(d, pixel);
    vec3 color = mix(vec3(0.04, 0.05, 0.07), mix(vec3(dot(field, vec3(0.3333))), field, 0.45), 0.5);
    vec2 cell = floor(p / SPACING);
    vec2 centre = cellCentre(cell);
    vec2 g = GRADIENT(centre, u_h);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, g, 0.0);
    return;
#endif
    float len = length(g);
    bool honest = abs(len - 1.0) <= 0.05;
    vec3 ink = honest ? TRUE_LENGTH : DEGRADED;
    // A flat or broken estimate has no direction: a dot instead of a needle.
    vec2 dir = len > 0.0 && len < 1e30 ? g / len : vec2(0.0);
    vec2 tip = centre + 0.4 * SPACING * dir;
    vec2 tail = centre - 0.4 * SPACING * dir;
    float halfWidth = max(0.6 * pixel, 0.012 * SPACING);
    color = drawLine(color, vec4(0.02, 0.03, 0.05, 0.7), sdSegment(p, tail, tip), halfWidth + pixel, pixel);
    color = drawLine(color, vec4(ink, 1.0), sdSegment(p, tail, tip), halfWidth, pixel);
    color = drawLine(color, vec4(ink, 1.0), length(p - tip), 2.2 * halfWidth + pixel, pixel);
    if (cell == u_ringed) color = drawLine(color, vec4(1.0), abs(length(p - centre) - 0.46 * SPACING), 0.7 * pixel, pixel);
    fragColor = vec4(color, 1.0);
#endif
}
