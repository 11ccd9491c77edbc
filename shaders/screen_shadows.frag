#version 460
#extension GL_GOOGLE_include_directive : require
// Screen-space shadows: one shadowed directional light's shadow term per pixel (draw.light_index),
// from the camera's depth (the G-buffer's, or the forward path's depth pre-pass), into that light's
// layer of the screen-space shadow texture. The deferred light and the forward base/add passes
// then read one texel instead of filtering cascades per light and pixel. Where nothing was drawn
// (depth 1: the sky) the light is unshadowed.
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "shadows.glsl"

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_shadow;

void main() {
    float depth = texelFetch(gbuffer_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (depth >= 1.0) {
        out_shadow = vec4(1.0);
        return;
    }
    LightData light = lights[draw.light_index];
    vec3 world_position = world_position_at(gl_FragCoord.xy, depth);
    vec3 to_light = -normalize(light.direction_spot.xyz);
    out_shadow = vec4(directional_shadow_seen(light.shadow, world_position, to_light));
}
