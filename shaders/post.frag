#version 460
// HDR -> 8-bit output. No tone mapping: colours are clamped to [0, 1], which is what Unity's
// built-in path shows for an HDR camera without post-processing effects.
layout(set = 0, binding = 0) uniform sampler2D hdr_color;

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

void main() {
    vec2 uv = in_ndc * 0.5 + 0.5;
    out_color = vec4(clamp(texture(hdr_color, uv).rgb, 0.0, 1.0), 1.0);
}
