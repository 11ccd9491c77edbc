#version 460
#extension GL_GOOGLE_include_directive : require
// A directional light per instance: one triangle over the screen at the far plane (z = 1), so a
// GREATER depth test passes exactly where geometry was drawn. No vertex buffer.
#include "frame.glsl"
#include "deferred_light_varyings.glsl"

void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(uv * 2.0 - 1.0, 1.0, 1.0);
    // The far-plane point is affine in screen position, so the ray to it interpolates exactly.
    vec4 far_point = view.inverse_view_projection * gl_Position;
    write_light_varyings(lights[instance_object(gl_InstanceIndex).material],
                         far_point.xyz / far_point.w - view.eye_position.xyz);
}
