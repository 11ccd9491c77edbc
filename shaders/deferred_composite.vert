#version 460
#extension GL_GOOGLE_include_directive : require
// The fused composite's triangle (deferred_composite.frag): over the screen at the far plane, so a
// GREATER depth test passes exactly where geometry was drawn. It hands on the draw's first light
// (the push constant names it; none for a composite without one) as the directional light's vertex
// shader does, with the ray that rebuilds world positions from depth, and its instance index: the
// batch's lights are the instances from there.
#include "frame.glsl"
#include "deferred_light_varyings.glsl"

layout(location = 4) flat out uint first_light_instance;

void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(uv * 2.0 - 1.0, 1.0, 1.0);
    vec4 far_point = view.inverse_view_projection * gl_Position;
    vec3 ray = far_point.xyz / far_point.w - view.eye_position.xyz;
    first_light_instance = uint(gl_InstanceIndex);
    if (draw.light_index == 0xFFFFFFFFu) {
        light_position_range = vec4(0.0);
        light_direction_spot = vec4(0.0);
        light_color_type = vec4(0.0);
        view_ray = ray;
    } else {
        write_light_varyings(lights[draw.light_index], ray);
    }
}
