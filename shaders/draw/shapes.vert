#version 300 es
// shaders/draw/shapes.vert — Level 4's outside view (widgets/parts/gl-shapes.ts): a quad of two
// triangles per shape, just large enough for the shape, half its stroke and half a pixel of soft edge;
// each of its six vertices reads the shape from three texels of u_shapes. Positions are the canvas's
// pixels with y down, as on a 2D canvas.
uniform highp sampler2D u_shapes;  // per shape, in a row: geometry, kind and width, ink
uniform vec2 u_resolution;

const int SHAPES_PER_ROW = 512;  // as widgets/parts/gl-shapes.ts writes them

flat out vec4 v_geometry;
flat out vec2 v_kind;
flat out vec4 v_ink;
out vec2 v_pixel;

const vec2 CORNERS[6] = vec2[6](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(-1.0, 1.0), vec2(1.0, -1.0), vec2(1.0, 1.0));

void main() {
    int shape = gl_VertexID / 6;
    ivec2 texel = ivec2(3 * (shape % SHAPES_PER_ROW), shape / SHAPES_PER_ROW);
    vec4 geometry = texelFetch(u_shapes, texel, 0);                    // a disc or a circle: centre xy and radius; a line: its two ends
    vec2 kind = texelFetch(u_shapes, texel + ivec2(1, 0), 0).xy;       // x: 0 a disc, 1 a circle's outline, 2 a line; y: the stroke's width in pixels
    vec4 ink = texelFetch(u_shapes, texel + ivec2(2, 0), 0);           // colour and opacity
    vec2 corner = CORNERS[gl_VertexID % 6];
    float reach = 0.5 * kind.y + 0.5;  // past it a pixel is not covered at all
    vec2 pixel;
    if (kind.x < 1.5) {
        pixel = geometry.xy + corner * (geometry.z + reach);
    } else {
        vec2 along = geometry.zw - geometry.xy;
        float halfLength = 0.5 * length(along);
        vec2 direction = halfLength > 0.0 ? along / (2.0 * halfLength) : vec2(1.0, 0.0);
        vec2 middle = 0.5 * (geometry.xy + geometry.zw);
        pixel = middle + direction * corner.x * (halfLength + reach) + vec2(-direction.y, direction.x) * corner.y * reach;
    }
    v_geometry = geometry;
    v_kind = kind;
    v_ink = ink;
    v_pixel = pixel;
    gl_Position = vec4(pixel / u_resolution * vec2(2.0, -2.0) + vec2(-1.0, 1.0), 0.0, 1.0);
}
