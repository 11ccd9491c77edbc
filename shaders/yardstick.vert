#version 460
// The yardstick passes' full-screen triangle (engine/vulkan/features/yardstick.cpp): no vertex
// buffer and no outputs, so what its passes cost is the rasterizer's and the targets' alone.
void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
