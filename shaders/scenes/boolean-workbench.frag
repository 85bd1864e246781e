#version 300 es
// shaders/scenes/boolean-workbench.frag — widgets/boolean-workbench.ts (levels/2-algebra.html): a
// circle a and a box b combined by union, intersection or subtraction; ghost lines for both outlines,
// the result's field beneath its bright edge. Twin: lib/scenes/boolean-workbench.ts.
precision highp float;
#include "../common/planePoint.glsl"
#include "../sdf/sdCircle.glsl"
#include "../sdf/sdBox2.glsl"
#include "../ops/opUnion.glsl"
#include "../ops/opIntersection.glsl"
#include "../ops/opSubtraction.glsl"
#include "../color/distanceColor.glsl"
#include "../draw/drawHandle.glsl"

uniform vec2 u_resolution;
uniform int u_op; // 0 union, 1 intersection, 2 subtraction (b with a cut away)
uniform vec2 u_circleCentre;
uniform vec2 u_boxCentre;
uniform int u_ringed; // 0 circle, 1 box, -1 none
out vec4 fragColor;

const float HALF_HEIGHT = 1.2;

float shapeA(vec2 p) { return sdCircle(p - u_circleCentre, 0.55); }
float shapeB(vec2 p) { return sdBox2(p - u_boxCentre, vec2(0.5, 0.35)); }

float map(vec2 p) {
    float a = shapeA(p), b = shapeB(p);
    if (u_op == 1) return opIntersection(a, b);
    if (u_op == 2) return opSubtraction(a, b);
    return opUnion(a, b);
}

void main() {
    vec2 p = planePoint(gl_FragCoord.xy, u_resolution, HALF_HEIGHT);
    float pixel = 2.0 * HALF_HEIGHT / u_resolution.y;
    float d = map(p);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, shapeA(p), shapeB(p), 1.0);
#else
    vec3 color = distanceColor(d, pixel);
    // Ghosts of the two outlines, dashed so they read as the inputs and not the result.
    float dash = step(0.5, fract((p.x + p.y) / (12.0 * pixel)));
    vec4 ghost = vec4(1.0, 1.0, 1.0, 0.55 * dash);
    color = drawLine(color, ghost, abs(shapeA(p)), 0.6 * pixel, pixel);
    color = drawLine(color, ghost, abs(shapeB(p)), 0.6 * pixel, pixel);
    color = drawHandle(color, p, u_circleCentre, pixel, u_ringed == 0);
    color = drawHandle(color, p, u_boxCentre, pixel, u_ringed == 1);
    fragColor = vec4(color, 1.0);
#endif
}
