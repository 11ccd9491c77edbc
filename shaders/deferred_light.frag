#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred light pass: one light at the geometry this fragment covers, from the G-buffer, with the
// same BRDF and attenuation as forward_add.frag (lighting.glsl) and no indirect light.
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "ldr_light_buffer.glsl"
#include "shadows.glsl"
#define DEFERRED_LIGHT_FRAGMENT
#include "deferred_light_varyings.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// 0: HDR radiance (added), 1: LDR exp2(-radiance) (multiplied into exp2(-sum)), 2: a count of 1 (added)
// for the light-overdraw view.
layout(constant_id = SPEC_OUTPUT) const uint OUTPUT = 0u;
// The batch's one light (draw.light_index) casts shadows: 1, a directional light, reads the
// screen-space shadow texture; 2, a spot or point light, samples its maps; 3, a directional light
// without the screen-space pass, samples its cascades here; 0 reads none. A constant of the
// pipeline, not a branch on the light: lavapipe would run both sides.
layout(constant_id = SPEC_SHADOWS) const uint SHADOWS = 0u;

layout(location = 0) out vec4 out_color;

void main() {
    if (OUTPUT == 2u) {
        out_color = vec4(1.0);
        return;
    }
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 world_position = world_position_along(view_ray, texelFetch(gbuffer_depth, pixel, 0).r);
    bool receives_shadows;
    Surface s = gbuffer_surface(pixel, receives_shadows);
    vec3 to_light;
    vec3 radiance;
    punctual_light(light_position_range, light_direction_spot, light_color_type, world_position, to_light, radiance);
    vec3 to_view = normalize(view.eye_position.xyz - world_position);
    // A shadowed light is a batch of its own, its index the draw's push constant: its shadow reads
    // are the same for every fragment.
    if (SHADOWS == 1u && receives_shadows) radiance *= screen_shadow(lights[draw.light_index].screen_layer, pixel);
    if (SHADOWS == 3u && receives_shadows && faces_light(s.normal, to_light)) {
        radiance *= directional_shadow_seen(lights[draw.light_index].shadow, world_position, to_light);
    }
    if (SHADOWS == 2u && receives_shadows) {
        radiance *= punctual_shadow(lights[draw.light_index].shadow, world_position, to_light, view.eye_position.xyz);
    }
    vec3 color = brdf_direct(s, to_view, to_light, radiance);
    out_color = vec4(OUTPUT == 1u ? ldr_light_encode(color) : color, 1.0);
}
