#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred reflections, Unity's way: into a reflection buffer, first the sky's map over every pixel
// where geometry was drawn, then each visible probe's box (back faces at or behind the geometry,
// so a camera inside the box is handled) blended over it by the probe's weight at the pixel:
// 1 inside its influence box, falling to 0 over the blend distance outside it (no fade when the
// tier does not blend). Then the buffer is added to RT3 as a light is (exp2-encoded in LDR).
// The same environment functions as the forward base pass, so both paths reflect the same maps.
#include "frame.glsl"
#include "lighting.glsl"
#include "gbuffer_inputs.glsl"
#include "ldr_light_buffer.glsl"
#include "environment.glsl"

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// 0: HDR radiance (added), 1: LDR exp2(-radiance) (multiplied into exp2(-sum)); the composite only.
layout(constant_id = SPEC_OUTPUT) const uint OUTPUT = 0u;
// 0: the sky, full screen; 1: a probe's box; 2: the reflection buffer into RT3.
layout(constant_id = SPEC_STAGE) const uint STAGE = 0u;
// The probe-weights view (render::DebugView::ProbeWeights): each box writes its probe's colour,
// the sky black, so the buffer shows which probes weigh in where.
layout(constant_id = SPEC_WEIGHTS) const bool WEIGHTS = false;

// render::probe_weight_colour: red, green, blue, yellow, magenta, cyan, white, again.
vec3 probe_weight_colour(uint probe) {
    const uint colours[7] = uint[7](1u, 2u, 4u, 3u, 5u, 6u, 7u);
    uint rgb = colours[probe % 7u];
    return vec3(float(rgb & 1u), float((rgb >> 1u) & 1u), float((rgb >> 2u) & 1u));
}

layout(location = 0) in vec2 in_ndc;
// A box's probe, the same for all its fragments (probe_box.vert reads it once a vertex, not once a
// pixel: a per-pixel read of the probes' buffer costs lavapipe a gather); the full-screen draws'
// vertex shader (reflections_fullscreen.vert) writes the sky's.
layout(location = 1) flat in vec4 in_box_min_blend;
layout(location = 2) flat in vec4 in_box_max_projection;
layout(location = 3) flat in vec4 in_position_map;
layout(location = 0) out vec4 out_color;

float probe_weight(ProbeData probe, vec3 position) {
    vec3 outside = max(max(probe.box_min_blend.xyz - position, position - probe.box_max_projection.xyz), vec3(0.0));
    float distance_outside = length(outside);
    float blend = probe.box_min_blend.w;
    if (frame.reflections.w < 0.5 || blend <= 0.0) return distance_outside > 0.0 ? 0.0 : 1.0;
    return clamp(1.0 - distance_outside / blend, 0.0, 1.0);
}

// The sky and the boxes write the reflected radiance (the same BRDF factor applies to every probe,
// so it is applied once, by the composite): they read only the depth, the normal and smoothness.
void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 position = world_position_at(gl_FragCoord.xy, texelFetch(gbuffer_depth, pixel, 0).r);
    vec3 to_view = normalize(view.eye_position.xyz - position);
    if (STAGE == 2u) {
        vec3 factor = indirect_specular_factor(gbuffer_surface(pixel), to_view);
        vec3 reflected = texelFetch(reflection_buffer, pixel, 0).rgb * factor;
        out_color = vec4(OUTPUT == 1u ? ldr_light_encode(reflected) : reflected, 1.0);
        return;
    }
    vec3 normal = normalize(texelFetch(gbuffer_normal, pixel, 0).rgb * 2.0 - 1.0);
    float smoothness = texelFetch(gbuffer_specular, pixel, 0).a;
    ProbeData probe = ProbeData(in_box_min_blend, in_box_max_projection, in_position_map);
    vec3 radiance = environment_radiance(normal, smoothness, to_view, position, probe, true);
    if (WEIGHTS) radiance = STAGE == 1u ? probe_weight_colour(draw.light_index) : vec3(0.0);
    out_color = vec4(radiance, STAGE == 1u ? probe_weight(probe, position) : 1.0);
}
