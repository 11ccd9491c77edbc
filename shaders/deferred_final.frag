#version 460
#extension GL_GOOGLE_include_directive : require
// LDR final pass: the light buffer holds exp2(-light); decode it into the output. The pipeline's
// depth test (GREATER at the far plane) runs it only where geometry was drawn.
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"

layout(location = 0) out vec4 out_color;

void main() {
    vec3 encoded = texelFetch(light_buffer, ivec2(gl_FragCoord.xy), 0).rgb;
    // The smallest 10-bit step already decodes past 1, where the 8-bit output clamps.
    out_color = vec4(-log2(max(encoded, vec3(1.0 / 4096.0))), 1.0);
}
