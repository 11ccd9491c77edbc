#version 460
#extension GL_GOOGLE_include_directive : require
// Debug views: one G-buffer target made visible in place of the shaded image. Colours (albedo,
// specular, emission) are shown as colours; data (smoothness, normals) so the PNG holds the stored
// values themselves.
#include "frame.glsl"
#include "ldr_light_buffer.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "shadows.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// engine::render::DebugView: 1 albedo, 2 specular, 3 smoothness, 4 normal, 5 emission, 6 depth,
// 7 light overdraw, 8 shadow cascades, 9 probe weights, then 10..17 the raw targets for the frame
// debugger: RT0 rgb, RT0 a, ... RT3 a.
layout(constant_id = SPEC_VIEW) const uint VIEW = 1u;
layout(constant_id = SPEC_LDR_ENCODED) const bool LDR_ENCODED = false;

// fullscreen.vert's output, unread here but declared so the interfaces match (no validation
// performance warning about a vertex output nothing consumes).
layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

// The output encodes linear to sRGB; this undoes it, so a stored value v lands in the PNG as v.
vec3 as_stored(vec3 v) {
    return mix(v / 12.92, pow((v + 0.055) / 1.055, vec3(2.4)), greaterThan(v, vec3(0.04045)));
}

vec3 heat(float lights) {
    if (lights < 0.5) return vec3(0.0);
    float t = clamp((lights - 1.0) / 7.0, 0.0, 1.0); // 1 light blue ... 8 or more red
    return vec3(t, 1.0 - abs(2.0 * t - 1.0), 1.0 - t);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(gbuffer_depth, pixel, 0).r;
    vec3 color = vec3(0.0);
    if (VIEW == 1u) {
        color = texelFetch(gbuffer_albedo, pixel, 0).rgb;
    } else if (VIEW == 2u) {
        color = texelFetch(gbuffer_specular, pixel, 0).rgb;
    } else if (VIEW == 3u) {
        color = as_stored(vec3(texelFetch(gbuffer_specular, pixel, 0).a));
    } else if (VIEW == 4u) {
        color = as_stored(texelFetch(gbuffer_normal, pixel, 0).rgb);
    } else if (VIEW == 5u) {
        vec3 stored = texelFetch(light_buffer, pixel, 0).rgb;
        color = LDR_ENCODED ? ldr_light_decode(stored) : stored;
    } else if (VIEW == 6u) {
        if (depth < 1.0) {
            float distance = length(world_position_at(gl_FragCoord.xy, depth) - view.eye_position.xyz);
            color = as_stored(vec3(exp2(-distance / 16.0)));
        }
    } else if (VIEW == 7u) {
        color = as_stored(heat(texelFetch(light_overdraw, pixel, 0).r));
    } else if (VIEW == 8u) {
        vec3 stored = texelFetch(light_buffer, pixel, 0).rgb;
        color = LDR_ENCODED ? ldr_light_decode(stored) : stored;
        if (depth < 1.0 && frame.main_light_shadow.z > 0.5) { // shadowed, with or without the screen-space pass
            uint index = uint(frame.main_light_shadow.y);
            float view_depth = -(view.view * vec4(world_position_at(gl_FragCoord.xy, depth), 1.0)).z;
            const vec3 tints[4] = vec3[4](vec3(1.0, 0.35, 0.35), vec3(0.35, 1.0, 0.35), vec3(0.35, 0.35, 1.0),
                                          vec3(1.0, 1.0, 0.35));
            int count = int(shadows[index].params.w);
            for (int c = 0; c < count; ++c) {
                if (view_depth < shadows[index].cascade_far[c]) {
                    color *= tints[c];
                    break;
                }
            }
        }
    } else if (VIEW == 9u) {
        // The weighted probe colours as stored, so the PNG holds the weights themselves.
        color = as_stored(texelFetch(reflection_buffer, pixel, 0).rgb);
    } else if (VIEW >= 10u && VIEW <= 17u) {
        // The stored values themselves (sRGB targets decode on read, so re-encode those).
        uint target = (VIEW - 10u) / 2u;
        vec4 texel = target == 0u   ? texelFetch(gbuffer_albedo, pixel, 0)
                     : target == 1u ? texelFetch(gbuffer_specular, pixel, 0)
                     : target == 2u ? texelFetch(gbuffer_normal, pixel, 0)
                                    : texelFetch(light_buffer, pixel, 0);
        bool srgb_target = target <= 1u;
        bool alpha = (VIEW - 10u) % 2u == 1u;
        // An sRGB target's alpha is linear, like every other stored value here.
        color = alpha ? as_stored(vec3(texel.a)) : (srgb_target ? texel.rgb : as_stored(texel.rgb));
    }
    out_color = vec4(color, 1.0);
}
