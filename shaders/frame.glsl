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

struct LightData {
    vec4 position_range;   // xyz world position, w range
    vec4 direction_spot;   // xyz direction the light travels, w cos(half spot angle)
    vec4 color_type;       // rgb colour * intensity, w type: 0 directional, 1 point, 2 spot
};
layout(set = 0, binding = 3, std430) readonly buffer LightBlock { LightData lights[]; };

// Per draw: which light an additive pass adds (DrawCommand::light).
layout(push_constant) uniform DrawBlock { uint light_index; } draw;

#endif
