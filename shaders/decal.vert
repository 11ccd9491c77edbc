#version 460
#extension GL_GOOGLE_include_directive : require
// A deferred decal's box (features/decals.cpp): the instance's object places the unit cube. What
// the fragments need of the box is made here once a vertex: world -> box space (the inverse of
// the object's affine matrix, as three rows) and the box's axes in world space.
#include "frame.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 0) flat out vec4 out_world_to_box[3]; // locations 0-2
layout(location = 3) flat out uint out_material;
layout(location = 4) flat out vec3 out_axis_x; // the texture's u
layout(location = 5) flat out vec3 out_axis_y; // the way the decal faces: it projects along -Y
layout(location = 6) flat out vec3 out_axis_z; // the texture's v

void main() {
    ObjectData box = instance_object(gl_InstanceIndex);
    gl_Position = view.view_projection * vec4(object_to_world(box, in_position), 1.0);
    // The rows are the affine part of the model matrix: its columns are the box's axes.
    mat4 model = transpose(mat4(box.model_rows[0], box.model_rows[1], box.model_rows[2], vec4(0.0, 0.0, 0.0, 1.0)));
    mat4 world_to_box = transpose(inverse(model));
    out_world_to_box[0] = world_to_box[0];
    out_world_to_box[1] = world_to_box[1];
    out_world_to_box[2] = world_to_box[2];
    out_material = object_material(box);
    out_axis_x = normalize(model[0].xyz);
    out_axis_y = normalize(model[1].xyz);
    out_axis_z = normalize(model[2].xyz);
}
