// Set 0, shared by every scene pass. Mirrors engine/render/gpu_layouts.hpp (ViewConstants,
// FrameConstants, ObjectGpu, MaterialGpu): change both together.
#ifndef FRAME_GLSL
#define FRAME_GLSL

// The view being drawn (the camera, a shadow cascade, a cube face): a dynamic uniform buffer that
// each view binds at its own offset.
layout(set = 0, binding = 5, std140) uniform ViewBlock {
    mat4 view;
    mat4 projection;
    mat4 view_projection;
    mat4 inverse_view_projection;
    vec4 eye_position;
    // Depth views: x normal offset of casters (world units, per unit of distance when z is 1),
    // y 1 / range when the view stores distance (point light faces); 0 for the camera.
    vec4 depth_params;
} view;

// What every view of the frame shares.
layout(set = 0, binding = 0, std140) uniform FrameBlock {
    vec4 ambient_sh[7]; // render::pack_ambient_sh: Unity's SHAr/g/b, SHBr/g/b, SHC (frame_ambient)
    vec4 main_light_direction; // towards the light; w = 1 when there is a main light
    vec4 main_light_color;
    vec4 sky_zenith;
    vec4 sky_horizon;
    vec4 ground;
    vec4 reflections; // x sky reflection intensity (y: the G-buffer pass adds it; its pipeline variant reads that)
    vec4 main_light_shadow; // x: the main light's screen-space shadow layer + 1 (0: none), y its shadow, z 1 shadowed
} frame;

#include "specialization_constants.h" // SPEC_<NAME>: the ids, generated from specialization_constants.txt
// The ambient light on a surface facing `n` (render::evaluate_ambient), from the harmonics as Unity
// packs them (render::pack_ambient_sh): a plain colour has the constant term only.
// AMBIENT_HARMONICS false (a pipeline constant): the frame's ambient is a plain colour, its
// constant term alone, and the seven dot products (about 8 ms of the peer's G-buffer pass on
// lavapipe) are not evaluated.
layout(constant_id = SPEC_AMBIENT_HARMONICS) const bool AMBIENT_HARMONICS = true;

vec3 frame_ambient(vec3 n) {
    if (!AMBIENT_HARMONICS) return max(vec3(frame.ambient_sh[0].w, frame.ambient_sh[1].w, frame.ambient_sh[2].w), 0.0);
    vec4 n1 = vec4(n, 1.0);
    vec4 quadratic = n.xyzz * n.yzzx;
    vec3 sum = vec3(dot(frame.ambient_sh[0], n1), dot(frame.ambient_sh[1], n1), dot(frame.ambient_sh[2], n1)) +
               vec3(dot(frame.ambient_sh[3], quadratic), dot(frame.ambient_sh[4], quadratic),
                    dot(frame.ambient_sh[5], quadratic)) +
               frame.ambient_sh[6].rgb * (n.x * n.x - n.y * n.y);
    return max(sum, vec3(0.0));
}

struct ObjectData {
    vec4 model_rows[3]; // the affine rows of the model matrix
    uint material;      // the material index; the top bit set: receives no shadows (object_material)
    uint probe0;
    uint probe1;
    float probe_weight;
};

uint object_material(ObjectData object) { return object.material & 0x7FFFFFFFu; }
bool object_receives_shadows(ObjectData object) { return (object.material & 0x80000000u) == 0u; }

vec3 object_to_world(ObjectData object, vec3 position) {
    vec4 p = vec4(position, 1.0);
    return vec3(dot(object.model_rows[0], p), dot(object.model_rows[1], p), dot(object.model_rows[2], p));
}

// The normal matrix from cofactors: det(A) * inverse(A)^T, with the determinant's sign kept so a
// mirrored object's normals still point out. Normals are renormalised per fragment, so the scale
// does not matter and no inverse is needed.
mat3 object_normal_matrix(ObjectData object) {
    vec3 a0 = vec3(object.model_rows[0].x, object.model_rows[1].x, object.model_rows[2].x);
    vec3 a1 = vec3(object.model_rows[0].y, object.model_rows[1].y, object.model_rows[2].y);
    vec3 a2 = vec3(object.model_rows[0].z, object.model_rows[1].z, object.model_rows[2].z);
    mat3 cofactor = mat3(cross(a1, a2), cross(a2, a0), cross(a0, a1));
    return dot(a0, cofactor[0]) < 0.0 ? -cofactor : cofactor;
}
layout(set = 0, binding = 1, std430) readonly buffer ObjectBlock { ObjectData objects[]; };
// A draw's instance i is objects[instances[firstInstance + i]]: the frontend writes each renderable's
// object once and draws refer to it by index (FramePlan::instances).
layout(set = 0, binding = 4, std430) readonly buffer InstanceBlock { uint instances[]; };
ObjectData instance_object(int instance_index) { return objects[instances[instance_index]]; }

struct MaterialData {
    vec4 albedo;
    vec4 emission; // rgb emission, a normal map scale
    float metallic;
    float smoothness;
    float alpha_cutoff;
    uint mode; // 0 opaque, 1 cutout, 2 fade, 3 transparent
    uint albedo_texture;    // texture slots: the backend binds them as set 1 (the shaders don't read these)
    uint normal_texture;
    uint occlusion_texture;
    uint emission_texture;
};
layout(set = 0, binding = 2, std430) readonly buffer MaterialBlock { MaterialData materials[]; };

struct LightData {
    vec4 position_range;   // xyz world position, w range
    vec4 direction_spot;   // xyz direction the light travels, w cos(half spot angle)
    vec4 color_type;       // rgb colour * intensity, w type: 0 directional, 1 point, 2 spot
    uint shadow;           // index into shadows[] (shadows.glsl), or 0xFFFFFFFF
    uint screen_layer;     // directional: its layer of the screen-space shadow texture
    uint pad0;
    uint pad1;
};
const uint NO_SHADOW = 0xFFFFFFFFu;
layout(set = 0, binding = 3, std430) readonly buffer LightBlock { LightData lights[]; };

// Set 1 is the pass's own: the material textures (forward_surface.glsl) or the deferred inputs
// (gbuffer_inputs.glsl).

// A tangent-space normal map's texel: x and y from red and green, z rebuilt (a tangent-space normal
// points out of the surface), as Unity's UnpackNormal does. One decoding serves an RGBA8 map (whose
// blue it ignores) and a BC5 one, which holds red and green alone (texture_compression.hpp).
vec3 unpack_normal(vec4 texel) {
    vec2 xy = texel.xy * 2.0 - 1.0;
    return vec3(xy, sqrt(max(1.0 - dot(xy, xy), 0.0)));
}

// Per draw: which light an additive pass adds (DrawCommand::light). A compute shader with push
// constants of its own defines FRAME_OWN_PUSH_CONSTANTS first.
#ifndef FRAME_OWN_PUSH_CONSTANTS
layout(push_constant) uniform DrawBlock { uint light_index; } draw;
#endif

#endif
