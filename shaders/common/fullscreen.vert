#version 300 es
// shaders/common/fullscreen.vert — one triangle that covers the screen; every widget's vertex stage.
out vec2 v_uv;

void main() {
    // gl_VertexID 0, 1, 2 → (0, 0), (2, 0), (0, 2): a triangle whose inner square is the viewport.
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_uv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
