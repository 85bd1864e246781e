#version 300 es
// shaders/draw/shapes.vert — Level 4's outside view (widgets/parts/gl-shapes.ts): a quad of two
// triangles per shape, just large enough for the shape, half its stroke and half a pixel of soft edge;
// each of its six vertices carries the shape. Positions are the canvas's pixels with y down, as on a
// 2D canvas.
layout(location = 0) in vec4 a_geometry;  // a disc or a circle: centre xy and radius; a line: its two ends
layout(location = 1) in vec2 a_kind;      // x: 0 a disc, 1 a circle's outline, 2 a line; y: the stroke's width in pixels
layout(location = 2) in vec4 a_ink;       // colour and opacity

uniform vec2 u_resolution;

flat out vec4 v_geometry;
flat out vec2 v_kind;
flat out vec4 v_ink;
out vec2 v_pixel;

const vec2 CORNERS[6] = vec2[6](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(-1.0, 1.0), vec2(1.0, -1.0), vec2(1.0, 1.0));

void main() {
    vec2 corner = CORNERS[gl_VertexID % 6];
    float reach = 0.5 * a_kind.y + 0.5;  // past it a pixel is not covered at all
    vec2 pixel;
    if (a_kind.x < 1.5) {
        pixel = a_geometry.xy + corner * (a_geometry.z + reach);
    } else {
        vec2 along = a_geometry.zw - a_geometry.xy;
        float halfLength = 0.5 * length(along);
        vec2 direction = halfLength > 0.0 ? along / (2.0 * halfLength) : vec2(1.0, 0.0);
        vec2 middle = 0.5 * (a_geometry.xy + a_geometry.zw);
        pixel = middle + direction * corner.x * (halfLength + reach) + vec2(-direction.y, direction.x) * corner.y * reach;
    }
    v_geometry = a_geometry;
    v_kind = a_kind;
    v_ink = a_ink;
    v_pixel = pixel;
    gl_Position = vec4(pixel / u_resolution * vec2(2.0, -2.0) + vec2(-1.0, 1.0), 0.0, 1.0);
}
