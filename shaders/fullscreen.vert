#version 460
// One triangle that covers the screen, at the far plane (z = 1) so the sky's LEQUAL depth test
// passes only where no geometry was drawn. No vertex buffer.
layout(location = 0) out vec2 out_ndc;

void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    out_ndc = uv * 2.0 - 1.0;
    gl_Position = vec4(out_ndc, 1.0, 1.0);
}
