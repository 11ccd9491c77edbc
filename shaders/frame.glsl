// Set 0, shared by every scene pass. Mirrors engine/render/frame_plan.hpp (FrameConstants,
// ObjectGpu, MaterialGpu): change both together.
#ifndef FRAME_GLSL
#define FRAME_GLSL

layout(set = 0, binding = 0, std140) uniform FrameBlock {
    mat4 view;
    mat4 projection;
    mat4 view_projection;
    mat4 inverse_view_projection;
    vec4 camera_position;
    vec4 ambient;
    vec4 main_light_direction; // towards the light; w = 1 when there is a main light
    vec4 main_light_color;
    vec4 sky_zenith;
    vec4 sky_horizon;
    vec4 ground;
} frame;

struct ObjectData {
    mat4 model;
    vec4 normal_matrix[3];
    uint material;
    uint padding0;
    uint padding1;
    uint padding2;
};
layout(set = 0, binding = 1, std430) readonly buffer ObjectBlock { ObjectData objects[]; };

struct MaterialData {
    vec4 albedo;
    vec4 emission;
    float metallic;
    float smoothness;
    float alpha_cutoff;
    uint mode; // 0 opaque, 1 cutout, 2 fade, 3 transparent
};
layout(set = 0, binding = 2, std430) readonly buffer MaterialBlock { MaterialData materials[]; };

#endif
