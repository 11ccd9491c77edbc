#version 460
#extension GL_GOOGLE_include_directive : require
// LDR final pass: the light buffer holds exp2(-light); decode it into the output. The pipeline's
// depth test (GREATER at the far plane) runs it only where geometry was drawn.
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "ldr_light_buffer.glsl"

// fullscreen.vert's output, unread here but declared so the interfaces match (no validation
// performance warning about a vertex output nothing consumes).
layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 encoded = texelFetch(light_buffer, ivec2(gl_FragCoord.xy), 0).rgb;
    out_color = vec4(ldr_light_decode(encoded), 1.0);
}
