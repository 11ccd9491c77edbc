#version 460
#extension GL_GOOGLE_include_directive : require
// A light volume (icosphere or spot pyramid) per instance: the instance's object places the unit
// mesh, and its `material` field is the light's index in the frame's lights.
#include "frame.glsl"

layout(location = 0) in vec3 in_position;

layout(location = 0) flat out uint out_light;

void main() {
    ObjectData volume = instance_object(gl_InstanceIndex);
    out_light = volume.material;
    gl_Position = frame.view_projection * vec4(object_to_world(volume, in_position), 1.0);
}
