#version 460
#extension GL_GOOGLE_include_directive : require
// Forward base pass: the main directional light, ambient, the object's reflection probes (or the
// sky's map) and emission.
#include "frame.glsl"
#include "lighting.glsl"
#include "forward_surface.glsl"
#include "shadows.glsl"
#include "environment.glsl"

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_world_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) flat in uint in_material;
layout(location = 4) in vec4 in_world_tangent;
layout(location = 5) flat in uint in_receives_shadows;
layout(location = 6) flat in uint in_probe0;
layout(location = 7) flat in uint in_probe1;
layout(location = 8) flat in float in_probe_weight;

layout(location = 0) out vec4 out_color;

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// 3: the main light casts shadows and the tier has no screen-space pass: its cascades are sampled
// here (a constant of the pipeline: lavapipe would run the taps of a branch not taken). Otherwise
// the main light's screen-space layer is read where the frame has one (main_light_shadow.x).
layout(constant_id = SPEC_SHADOWS) const uint SHADOWS = 0u;

void main() {
    MaterialData material = material_from_vertex();
    float alpha;
    vec3 emission;
    Surface s = forward_surface(material, in_world_normal, in_world_tangent, in_uv, alpha, emission);
    vec3 to_view = normalize(view.eye_position.xyz - in_world_position);
    vec3 color = ambient_and_emission(s, emission) + environment_specular(s, to_view, in_world_position, in_probe0, in_probe1, in_probe_weight);
    if (frame.main_light_direction.w > 0.0) {
        // The main light's shadow; Fade and Transparent objects receive none (Unity's rule).
        float shadow = 1.0;
        vec3 to_light = normalize(frame.main_light_direction.xyz);
        bool receives = in_receives_shadows != 0u && material.mode < 2u;
        if (SHADOWS == 3u) {
            if (receives && faces_light(s.normal, to_light)) {
                shadow = directional_shadow_seen(uint(frame.main_light_shadow.y), in_world_position, to_light);
            }
        } else if (frame.main_light_shadow.x > 0.5 && receives) {
            shadow = screen_shadow(uint(frame.main_light_shadow.x) - 1u, ivec2(gl_FragCoord.xy));
        }
        color += brdf_direct(s, to_view, to_light, frame.main_light_color.rgb * shadow);
    }
    out_color = forward_output(material, color, alpha);
}
