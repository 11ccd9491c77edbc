#version 460
// The deferred reflections' full-screen draws (the sky's stage, the composite into RT3):
// fullscreen.vert's triangle, with the interface deferred_reflections.frag declares for a box's
// probe, here the sky's (no map).
layout(location = 0) out vec2 out_ndc;
layout(location = 1) flat out vec4 out_box_min_blend;
layout(location = 2) flat out vec4 out_box_max_projection;
layout(location = 3) flat out vec4 out_position_map;

void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    out_ndc = uv * 2.0 - 1.0;
    gl_Position = vec4(out_ndc, 1.0, 1.0);
    out_box_min_blend = vec4(0.0);
    out_box_max_projection = vec4(0.0);
    out_position_map = vec4(0.0, 0.0, 0.0, -1.0);
}
