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

// 0: HDR radiance (added), 1: LDR exp2(-radiance) (multiplied into exp2(-sum)); the composite only.
layout(constant_id = 0) const uint OUTPUT = 0u;
// 0: the sky, full screen; 1: a probe's box; 2: the reflection buffer into RT3.
layout(constant_id = 1) const uint STAGE = 0u;

layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;

float probe_weight(uint probe, vec3 position) {
    vec3 box_min = probes[probe].box_min_blend.xyz;
    vec3 box_max = probes[probe].box_max_projection.xyz;
    vec3 outside = max(max(box_min - position, position - box_max), vec3(0.0));
    float distance_outside = length(outside);
    float blend = probes[probe].box_min_blend.w;
    if (frame.reflections.w < 0.5 || blend <= 0.0) return distance_outside > 0.0 ? 0.0 : 1.0;
    return clamp(1.0 - distance_outside / blend, 0.0, 1.0);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    if (STAGE == 2u) {
        vec3 reflected = texelFetch(reflection_buffer, pixel, 0).rgb;
        out_color = vec4(OUTPUT == 1u ? ldr_light_encode(reflected) : reflected, 1.0);
        return;
    }
    vec3 position = world_position_at(gl_FragCoord.xy, texelFetch(gbuffer_depth, pixel, 0).r);
    Surface s = gbuffer_surface(pixel);
    vec3 to_view = normalize(view.eye_position.xyz - position);
    uint probe = STAGE == 1u ? draw.light_index : NO_PROBE; // a box's probe: the draw's push constant
    vec3 specular = indirect_specular(s, to_view, environment_radiance(s, to_view, position, probe, true));
    out_color = vec4(specular, STAGE == 1u ? probe_weight(probe, position) : 1.0);
}
