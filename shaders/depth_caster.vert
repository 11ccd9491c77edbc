#version 460
#extension GL_GOOGLE_include_directive : require
// Depth views' vertices (shadow casters, the camera's depth pre-pass): the position, moved in along
// the normal by the view's normal bias (ViewConstants::depth_params), and what the fragment stage
// some of them have (depth_caster.frag) reads: the world position, the uv and the material. A lean
// shader of its own, as Unity's ShadowCaster pass is: forward.vert's tangents, probes and material
// factors cost every caster vertex of every cascade (lavapipe, the Shadows scene's deferred frame
// with shadows: 4% of its instructions).
#include "frame.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent; // unused: the meshes' one vertex layout has it

layout(location = 0) out vec3 out_world_position;
layout(location = 2) out vec2 out_uv;
layout(location = 3) flat out uint out_material;

void main() {
    ObjectData object = instance_object(gl_InstanceIndex);
    vec4 world = vec4(object_to_world(object, in_position), 1.0);
    // Unity's normal bias: casters move in along their normals by a texel's size at their
    // distance from the light (forward.vert did the same for these views; 0 for the camera).
    if (view.depth_params.x != 0.0) {
        vec3 normal = object_normal_matrix(object) * in_normal;
        float scale = view.depth_params.z > 0.0 ? distance(world.xyz, view.eye_position.xyz) : 1.0;
        world.xyz -= normalize(normal) * (view.depth_params.x * scale);
    }
    out_world_position = world.xyz;
    out_uv = in_uv;
    out_material = object_material(object);
    gl_Position = view.view_projection * world;
}
