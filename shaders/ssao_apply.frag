#version 460
// Ambient occlusion over the forward path's whole image (features/ambient_occlusion.cpp): the
// scene colour multiplies by it (the blend: colour * ao).
layout(set = 1, binding = 7) uniform sampler2D ambient_occlusion;
layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

void main() {
    float ao = texelFetch(ambient_occlusion, ivec2(gl_FragCoord.xy), 0).r;
    out_color = vec4(ao, ao, ao, 1.0);
}
