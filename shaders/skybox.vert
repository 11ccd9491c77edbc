#version 460
#extension GL_GOOGLE_include_directive : require
// The sky's full-screen triangle (as fullscreen.vert: at the far plane, so the sky's LEQUAL depth
// test passes only where no geometry was drawn), with the view ray through each corner. The ray
// (the far point's homogeneous position minus the eye's, unnormalised) is linear across the
// screen, so the fragments get it interpolated instead of each doing the 4x4 unprojection.
#include "frame.glsl"

layout(location = 0) out vec3 out_ray;

void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    vec2 ndc = uv * 2.0 - 1.0;
    vec4 far_point = view.inverse_view_projection * vec4(ndc, 1.0, 1.0);
    out_ray = far_point.xyz - view.eye_position.xyz * far_point.w;
    gl_Position = vec4(ndc, 1.0, 1.0);
}
