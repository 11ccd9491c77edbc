#version 460
#extension GL_GOOGLE_include_directive : require
// Mesh vertices for the forward passes; the object comes from gl_InstanceIndex (which includes
// firstInstance), so one draw can cover an instanced batch.
#include "frame.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;

layout(location = 0) out vec3 out_world_position;
layout(location = 1) out vec3 out_world_normal;
layout(location = 2) out vec2 out_uv;
layout(location = 3) flat out uint out_material;
layout(location = 4) out vec4 out_world_tangent; // xyz tangent, w bitangent sign
layout(location = 5) flat out uint out_receives_shadows;
// The object's reflection probes and the first one's weight (environment.glsl).
layout(location = 6) flat out uint out_probe0;
layout(location = 7) flat out uint out_probe1;
layout(location = 8) flat out float out_probe_weight;
// The material's factors, read once per vertex: a per-fragment read of the material buffer is a
// gather per lane on lavapipe (forward_surface.glsl's material_from_vertex rebuilds it).
layout(location = 9) flat out vec4 out_material_albedo;
layout(location = 10) flat out vec4 out_material_emission;
layout(location = 11) flat out vec4 out_material_params; // metallic, smoothness, alpha cutoff, mode

void main() {
    ObjectData object = instance_object(gl_InstanceIndex);
    vec4 world = vec4(object_to_world(object, in_position), 1.0);
    mat3 normal_matrix = object_normal_matrix(object);
    out_world_normal = normal_matrix * in_normal;
    out_world_position = world.xyz; // camera views only: depth views draw with depth_caster.vert
    // Tangents lie in the surface and follow the model matrix; a mirrored object flips the
    // bitangent (the cofactor's determinant sign tells which).
    mat3 linear = transpose(mat3(object.model_rows[0].xyz, object.model_rows[1].xyz, object.model_rows[2].xyz));
    float mirrored = dot(linear[0], cross(linear[1], linear[2])) < 0.0 ? -1.0 : 1.0;
    out_world_tangent = vec4(linear * in_tangent.xyz, in_tangent.w * mirrored);
    out_uv = in_uv;
    out_material = object_material(object);
    MaterialData material = materials[out_material];
    out_material_albedo = material.albedo;
    out_material_emission = material.emission;
    out_material_params = vec4(material.metallic, material.smoothness, material.alpha_cutoff, float(material.mode));
    out_receives_shadows = object_receives_shadows(object) ? 1u : 0u;
    out_probe0 = object.probe0;
    out_probe1 = object.probe1;
    out_probe_weight = object.probe_weight;
    gl_Position = view.view_projection * world;
}
