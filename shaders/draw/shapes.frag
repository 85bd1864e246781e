#version 300 es
// shaders/draw/shapes.frag — Level 4's outside view (widgets/parts/gl-shapes.ts): how much of a pixel
// each shape covers, from its signed distance in pixels, so every circle and line is antialiased by
// the same formulas the course teaches. Shapes blend over each other in the order they are drawn.
precision highp float;
#include "../sdf/sdCircle.glsl"
#include "../sdf/sdSegment.glsl"

flat in vec4 v_geometry;
flat in vec2 v_kind;
flat in vec4 v_ink;
in vec2 v_pixel;
out vec4 fragColor;

float shapeDistance(vec2 p) {
    if (v_kind.x < 0.5) return sdCircle(p - v_geometry.xy, v_geometry.z);
    if (v_kind.x < 1.5) return abs(sdCircle(p - v_geometry.xy, v_geometry.z)) - 0.5 * v_kind.y;
    return sdSegment(p, v_geometry.xy, v_geometry.zw) - 0.5 * v_kind.y;
}

void main() {
    // Covered as far as the edge lies beyond the pixel's centre, over one pixel's width.
    float coverage = clamp(0.5 - shapeDistance(v_pixel), 0.0, 1.0);
    if (coverage == 0.0) discard;
    fragColor = vec4(v_ink.rgb, v_ink.a * coverage);
}
