#version 460
#extension GL_GOOGLE_include_directive : require
// Forward additive pass: one more per-pixel light (draw.light_index), added to what the base pass
// wrote. No ambient, no emission: those were the base pass's.
#include "frame.glsl"
#include "lighting.glsl"
#include "forward_surface.glsl"
#include "shadows.glsl"

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_world_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) flat in uint in_material;
layout(location = 4) in vec4 in_world_tangent;
layout(location = 5) flat in uint in_receives_shadows;

layout(location = 0) out vec4 out_color;

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// The light's shadows, a constant of the pipeline (a branch on the light would run both sides on
// lavapipe): 0 none, 1 its screen-space shadow texture (directional), 2 its maps (spot, point),
// 3 its cascades sampled here (directional, no screen-space pass).
layout(constant_id = SPEC_SHADOWS) const uint SHADOWS = 0u;

void main() {
    MaterialData material = material_from_vertex();
    float alpha;
    vec3 emission;
    Surface s = forward_surface(material, in_world_normal, in_world_tangent, in_uv, alpha, emission);
    LightData light = lights[draw.light_index];
    vec3 to_light;
    vec3 radiance;
    punctual_light(light.position_range, light.direction_spot, light.color_type, in_world_position, to_light, radiance);
    // Shadows as the deferred light pass has them; Fade and Transparent objects receive none.
    bool receives = in_receives_shadows != 0u && material.mode < 2u;
    if (SHADOWS == 1u && receives) radiance *= screen_shadow(light.screen_layer, ivec2(gl_FragCoord.xy));
    if (SHADOWS == 3u && receives && faces_light(s.normal, to_light)) {
        radiance *= directional_shadow_seen(light.shadow, in_world_position, to_light);
    }
    if (SHADOWS == 2u && receives) {
        radiance *= punctual_shadow(light.shadow, in_world_position, to_light, view.eye_position.xyz);
    }
    vec3 to_view = normalize(view.eye_position.xyz - in_world_position);
    out_color = forward_output(material, brdf_direct(s, to_view, to_light, radiance), alpha);
}
