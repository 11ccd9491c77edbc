#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred G-buffer pass: the surface the forward passes would light (the same material sampling,
// forward_surface.glsl), stored for the light passes, and the light the surface has before any
// direct light (ambient + emission) as the light buffer's start.
#include "frame.glsl"
#include "lighting.glsl"
#include "forward_surface.glsl"
#include "ldr_light_buffer.glsl"
#include "environment.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// LDR: the light buffer holds exp2(-light), so the light passes can multiply into an 8/10-bit target.
layout(constant_id = SPEC_LDR_ENCODED) const bool LDR_ENCODED = false;
// Deferred reflections "no support": the G-buffer pass reflects the object's probes itself, as the
// forward base pass does. A pipeline variant,
// not a uniform branch: a uniform test kept its whole sky evaluation in lavapipe's compiled shader
// (the driver folds uniform branches only while they sit in the first uniform block), which cost
// the G-buffer pass 60% in the manylights scene.
layout(constant_id = SPEC_REFLECTIONS_HERE) const bool REFLECTIONS_HERE = false;

layout(location = 0) in vec3 in_world_position;
layout(location = 1) in vec3 in_world_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) flat in uint in_material;
layout(location = 4) in vec4 in_world_tangent;
layout(location = 5) flat in uint in_receives_shadows;
layout(location = 6) flat in uint in_probe0;
layout(location = 7) flat in uint in_probe1;
layout(location = 8) flat in float in_probe_weight;

layout(location = 0) out vec4 out_albedo;   // RT0: diffuse colour, occlusion
layout(location = 1) out vec4 out_specular; // RT1: specular colour, smoothness
layout(location = 2) out vec4 out_normal;   // RT2: world normal * 0.5 + 0.5, receives shadows (1 or 0)
layout(location = 3) out vec4 out_light;    // RT3: ambient + emission

void main() {
    MaterialData material = material_from_vertex();
    float alpha;
    vec3 emission;
    Surface s = forward_surface(material, in_world_normal, in_world_tangent, in_uv, alpha, emission);
    vec3 light = ambient_and_emission(s, emission);
    // Deferred reflections "no support": the G-buffer pass adds the object's probes' reflection
    // to the emission it writes, as the forward base pass does.
    if (REFLECTIONS_HERE) {
        light += environment_specular(s, normalize(view.eye_position.xyz - in_world_position), in_world_position,
                                      in_probe0, in_probe1, in_probe_weight);
    }
    out_albedo = vec4(s.diffuse, s.occlusion);
    out_specular = vec4(s.specular, s.smoothness);
    out_normal = vec4(s.normal * 0.5 + 0.5, float(in_receives_shadows));
    out_light = vec4(LDR_ENCODED ? ldr_light_encode(light) : light, 1.0);
}
