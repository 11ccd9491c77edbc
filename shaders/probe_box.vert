#version 460
#extension GL_GOOGLE_include_directive : require
// A deferred reflection probe's box: the instance's object scales the unit cube to the probe's
// grown box (its probe is the draw's push constant, for the fragment shader).
#include "frame.glsl"
#include "probes.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 0) out vec2 out_ndc; // what deferred_reflections.frag declares; it reads gl_FragCoord
// The box's probe, flat: read here once a vertex instead of once a pixel.
layout(location = 1) flat out vec4 out_box_min_blend;
layout(location = 2) flat out vec4 out_box_max_projection;
layout(location = 3) flat out vec4 out_position_map;

void main() {
    ObjectData box = instance_object(gl_InstanceIndex);
    gl_Position = view.view_projection * vec4(object_to_world(box, in_position), 1.0);
    out_ndc = gl_Position.xy / gl_Position.w;
    ProbeData probe = probes[draw.light_index];
    out_box_min_blend = probe.box_min_blend;
    out_box_max_projection = probe.box_max_projection;
    out_position_map = probe.position_map;
}
