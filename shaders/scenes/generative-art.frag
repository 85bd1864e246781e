#version 300 es
// shaders/scenes/generative-art.frag — widgets/generative-art.ts (levels/2-algebra.html): the
// algebra of shapes as a picture to shape and keep; its contours painted with a cosine palette.
// Twin: lib/scenes/generative-art.ts.
precision highp float;
#include "../common/planePoint.glsl"
#include "../sdf/sdCircle.glsl"
#include "../sdf/sdEquilateralTriangle.glsl"
#include "../ops/opWave.glsl"
#include "../ops/opMirror.glsl"
#include "../ops/opRepeat.glsl"
#include "../ops/opSmoothUnion.glsl"
#include "../color/palette.glsl"

uniform vec2 u_resolution;
uniform float u_period;
uniform float u_blend;
uniform float u_warp;
uniform float u_rings;
uniform float u_hue;
out vec4 fragColor;

const float HALF_HEIGHT = 1.2;

float map(vec2 p) {
    vec2 q = opMirror(opWave(p, u_warp, 2.5));
    vec2 cell = opRepeat(q, vec2(u_period));
    float dots = sdCircle(cell, 0.16 * u_period);
    float triangle = sdEquilateralTriangle(q - vec2(0.75, -0.05), 0.45);
    return opSmoothUnion(dots, triangle, u_blend);
}

#include "../analysis/gradientLength2.glsl"

void main() {
    vec2 p = planePoint(gl_FragCoord.xy, u_resolution, HALF_HEIGHT);
    float pixel = 2.0 * HALF_HEIGHT / u_resolution.y;
    float d = map(p);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, 0.0, 0.0, 1.0);
#else
    // Bands of colour between contours u_rings per unit apart, dimming with distance; the shapes in
    // deep ink. Edges are one pixel of t wide, measured with the field's own slope, so they stay
    // sharp where the blend has flattened the field.
    float t = d * u_rings;
    float width = u_rings * gradientLength2(p, pixel) * pixel;
    vec3 color = palette(floor(t) * 0.13 + u_hue, vec3(0.5), vec3(0.5), vec3(1.0), vec3(0.0, 0.1, 0.2));
    color *= 0.45 + 0.55 * exp(-1.2 * max(d, 0.0));
    color *= mix(0.15, 1.0, smoothstep(0.0, 1.5 * width, abs(fract(t + 0.5) - 0.5)));
    color = mix(vec3(0.04, 0.05, 0.08), color, smoothstep(-width, width, t));
    fragColor = vec4(color, 1.0);
#endif
}
