#version 460
#extension GL_GOOGLE_include_directive : require
// A deferred reflection probe's box: the instance's object scales the unit cube to the probe's
// grown box (its probe is the draw's push constant, for the fragment shader).
#include "frame.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 0) out vec2 out_ndc; // what deferred_reflections.frag declares; it reads gl_FragCoord

void main() {
    ObjectData box = instance_object(gl_InstanceIndex);
    gl_Position = view.view_projection * vec4(object_to_world(box, in_position), 1.0);
    out_ndc = gl_Position.xy / gl_Position.w;
}
