#version 460
#extension GL_GOOGLE_include_directive : require
// A directional light per instance: one triangle over the screen at the far plane (z = 1), so a
// GREATER depth test passes exactly where geometry was drawn. No vertex buffer.
#include "frame.glsl"

layout(location = 0) flat out uint out_light;

void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(uv * 2.0 - 1.0, 1.0, 1.0);
    out_light = instance_object(gl_InstanceIndex).material;
}
