#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred reflections pass, its first draw: the sky's reflection on every pixel where geometry was
// drawn, from the G-buffer's surface, added to the light buffer (RT3) the way a light is. The same
// environment_specular() as the forward base pass, so both paths reflect the same sky. (The probe
// boxes that follow in Unity's pass add nothing yet: probes are not captured.)
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "ldr_light_buffer.glsl"
#include "environment.glsl"

// 0: HDR radiance (added), 1: LDR exp2(-radiance) (multiplied into exp2(-sum)).
layout(constant_id = 0) const uint OUTPUT = 0u;

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 world_position = world_position_at(gl_FragCoord.xy, texelFetch(gbuffer_depth, pixel, 0).r);
    Surface s = gbuffer_surface(pixel);
    vec3 color = environment_specular(s, normalize(view.eye_position.xyz - world_position));
    out_color = vec4(OUTPUT == 1u ? ldr_light_encode(color) : color, 1.0);
}
