#version 460
#extension GL_GOOGLE_include_directive : require
// The fused composite (render::DeferredPasses::Fused), where geometry was drawn: what Unity's
// layout spreads over four full-screen draws, from one read of the G-buffer. It adds
// - the reflections: the sky's map, or the probe boxes' reflection buffer over it (the boxes'
//   alpha is what they cover, so the sky fills the rest, as Unity's sky-first buffer holds), times
//   the indirect-specular factor (deferred_reflections.frag's composite);
// - the draw's directional lights (deferred_light.frag): one shadowed one, or a full-screen batch of
//   up to render::kCompositeLights unshadowed ones, each of which Unity's layout draws full screen;
// - LDR: the light buffer decoded (deferred_final.frag), so the sum goes straight to the output;
//   HDR: the sum is added to RT3 by the blend.
// Only where geometry was drawn (the depth test): a branch on the depth instead would cost every
// pixel both sides on lavapipe.
// The same functions as those shaders, so both layouts compute the same terms: only the LDR
// buffer's rounding of each term differs (a term added here is not rounded to a 10-bit code).
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "ldr_light_buffer.glsl"
#include "shadows.glsl"
#include "environment.glsl"
#define DEFERRED_LIGHT_FRAGMENT
#include "deferred_light_varyings.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// 0: HDR radiance (added to RT3), 1: LDR, the light buffer decoded plus the rest (the output).
layout(constant_id = SPEC_OUTPUT) const uint OUTPUT = 0u;
// What it reflects: 0 nothing, 1 the sky's map, 2 the boxes' buffer over the sky's map.
layout(constant_id = SPEC_STAGE) const uint STAGE = 0u;
// The draw adds LIGHTS directional lights: the first (draw.light_index, in the varyings) shadowed
// when SHADOWS is 1 (the screen-space shadows) or 3 (its cascades sampled here, below tier 3); the
// others, unshadowed, are the batch's next instances (instance i names light i, as the full-screen
// light draw's instances do).
layout(constant_id = SPEC_LIGHTS) const uint LIGHTS = 0u;
layout(constant_id = SPEC_SHADOWS) const uint SHADOWS = 0u;
layout(location = 4) flat in uint first_light_instance;

layout(location = 0) out vec4 out_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 position = world_position_along(view_ray, texelFetch(gbuffer_depth, pixel, 0).r);
    bool receives_shadows;
    Surface s = gbuffer_surface(pixel, receives_shadows);
    vec3 to_view = normalize(view.eye_position.xyz - position);
    vec3 color = vec3(0.0);
    if (STAGE != 0u) {
        const ProbeData sky = ProbeData(vec4(0.0), vec4(0.0), vec4(0.0, 0.0, 0.0, -1.0));
        vec3 reflected = environment_radiance(s.normal, s.smoothness, to_view, position, sky, true);
        if (STAGE == 2u) {
            vec4 boxes = texelFetch(reflection_buffer, pixel, 0);
            reflected = boxes.rgb + reflected * (1.0 - boxes.a);
        }
        color += reflected * indirect_specular_factor(s, to_view);
    }
    if (LIGHTS > 0u) {
        vec3 to_light;
        vec3 radiance;
        punctual_light(light_position_range, light_direction_spot, light_color_type, position, to_light, radiance);
        if (SHADOWS == 1u && receives_shadows) radiance *= screen_shadow(lights[draw.light_index].screen_layer, pixel);
        if (SHADOWS == 3u && receives_shadows && faces_light(s.normal, to_light)) {
            radiance *= directional_shadow_seen(lights[draw.light_index].shadow, position, to_light);
        }
        color += brdf_direct(s, to_view, to_light, radiance);
    }
    for (uint i = 1u; i < LIGHTS; ++i) {
        LightData light = lights[instance_object(int(first_light_instance + i)).material];
        vec3 to_light;
        vec3 radiance;
        punctual_light(light.position_range, light.direction_spot, light.color_type, position, to_light, radiance);
        color += brdf_direct(s, to_view, to_light, radiance);
    }
    if (OUTPUT == 1u) color += ldr_light_decode(texelFetch(light_buffer, pixel, 0).rgb);
    out_color = vec4(color, 1.0);
}
