#version 460
#extension GL_GOOGLE_include_directive : require
// A light volume (icosphere or spot pyramid) per instance: the instance's object places the unit
// mesh, and its `material` field is the light's index in the frame's lights.
#include "frame.glsl"
#include "deferred_light_varyings.glsl"

layout(location = 0) in vec3 in_position;

void main() {
    ObjectData volume = instance_object(gl_InstanceIndex);
    vec3 world = object_to_world(volume, in_position);
    // The volume's surface point is affine in world space, so its perspective-correct
    // interpolation is the exact camera-to-surface ray at every fragment.
    write_light_varyings(lights[volume.material], world - view.eye_position.xyz);
    gl_Position = view.view_projection * vec4(world, 1.0);
}
