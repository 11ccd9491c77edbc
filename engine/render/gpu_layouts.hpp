#pragma once
// The data the shaders read as the frame plan hands it over: each struct below is byte for byte a
// GLSL block (std430 storage buffers, std140 uniform blocks), and the backend copies the plan's
// arrays into its buffers as they are. Change a struct and its GLSL block together; the
// static_asserts hold the sizes the shaders assume.
//
// What the planner decided is not read back out of these packed numbers: the plan carries it in
// plain fields of its own beside them (frame_plan.hpp: FramePlan::light_info,
// reflections_in_gbuffer, volume_lights, DrawCommand::probe), filled where the GPU data is written.
#include <array>
#include <cstdint>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace engine::render {

// GPU-ready per-object data (std430, 64 bytes): shaders/frame.glsl's ObjectData, the array of its
// ObjectBlock (set 0, binding 1). The shaders read objects[instances[gl_InstanceIndex]]. The model
// matrix is stored as its three affine rows (the fourth is 0 0 0 1); the vertex shader derives the
// normal matrix from cofactors, so the frontend writes half the bytes a mat4 + mat3 would take.
struct alignas(16) ObjectGpu { // aligned for 16-byte (streaming) stores; std430 layout unchanged
    glm::vec4 model_rows[3];
    // The material index (and kObjectReceivesNoShadows); a light volume's or a tiled-lighting
    // instance's light (FramePlan::lights), a deferred probe box's probe (FramePlan::probes).
    std::uint32_t material;
    std::uint32_t probe[2]; // reflection probes for forward lighting (kNoObjectProbe = the sky)
    float probe_weight;     // weight of probe[0]; probe[1] gets 1 - probe_weight
};
static_assert(sizeof(ObjectGpu) == 64);
// The full model matrix of an object (for tests and tools; the GPU reads the rows).
glm::mat4 model_matrix(const ObjectGpu& object);
// What the vertex shader uses for normals (shaders/frame.glsl): the cofactor matrix with the
// determinant's sign, i.e. the inverse-transpose up to a positive scale. Normalise after use.
glm::mat3 normal_matrix(const ObjectGpu& object);
inline constexpr std::uint32_t kNoObjectProbe = 0xFFFFFFFFu;
// ObjectGpu::material's top bit: the object receives no shadows (MeshRef::receive_shadows false).
// The rest is the material index (shaders/frame.glsl's object_material).
inline constexpr std::uint32_t kObjectReceivesNoShadows = 0x80000000u;

// Texture slots the shaders sample: the first two are the backend's defaults, a scene's texture i
// is slot kFirstSceneTexture + i.
inline constexpr std::uint32_t kWhiteTexture = 0;      // albedo, occlusion, emission when none
inline constexpr std::uint32_t kFlatNormalTexture = 1; // normal map when none
inline constexpr std::uint32_t kFirstSceneTexture = 2;
inline constexpr std::uint32_t kMaxTextures = 256; // slots, defaults included

// GPU-ready material parameters (std430, 64 bytes), colours linear: shaders/frame.glsl's
// MaterialData, the array of its MaterialBlock (set 0, binding 2).
struct MaterialGpu {
    glm::vec4 albedo;
    glm::vec4 emission; // rgb emission, a = normal map scale
    float metallic;
    float smoothness;
    float alpha_cutoff;
    std::uint32_t mode;                           // scene::RenderingMode
    std::uint32_t albedo_texture = kWhiteTexture; // texture slots (see kFirstSceneTexture)
    std::uint32_t normal_texture = kFlatNormalTexture;
    std::uint32_t occlusion_texture = kWhiteTexture; // occlusion in the red channel
    std::uint32_t emission_texture = kWhiteTexture;
};
static_assert(sizeof(MaterialGpu) == 64);

// GPU-ready light (std430, 64 bytes): shaders/frame.glsl's LightData, the array of its LightBlock
// (set 0, binding 3). Indexed by DrawCommand::light and by light volume instances. The CPU's
// record of the same light (its kind, its shadow filter) is FramePlan::light_info, same index.
inline constexpr std::uint32_t kNoShadow = 0xFFFFFFFFu;
struct LightGpu {
    glm::vec4 position_range;               // xyz world position, w range
    glm::vec4 direction_spot;               // xyz direction the light travels, w cos(half spot angle)
    glm::vec4 color_type;                   // rgb colour * intensity, w type (0 directional, 1 point, 2 spot)
    std::uint32_t shadow = kNoShadow;       // index into FramePlan::shadows
    std::uint32_t screen_layer = kNoShadow; // directional: its layer of the screen-space shadow texture
    std::uint32_t pad[2] = {};
};
static_assert(sizeof(LightGpu) == 64);

// GPU-ready shadow of one light (std430, 480 bytes): shaders/shadows.glsl's ShadowData, the array
// of its ShadowBlock (set 0, binding 6). LightGpu::shadow indexes these. The maps are layers of
// the ShadowMapKind's depth array (frame_plan.hpp): cascade i, the spot's one map, or the point
// light's six cube faces (each face a layer, storing distance / range).
struct ShadowGpu {
    glm::mat4 world_to_map[6]; // world -> (map u, v in 0..1, depth); cascades i, spot [0], cube face f
    glm::vec4 cascade_far;     // directional: the camera view depth where each cascade ends (a point uses
                               // the first it is nearer than)
    glm::vec4 cascade_texel;   // directional: each cascade's texel in world units; others: x per unit distance
    glm::vec4 params;          // x strength, y ShadowMapKind, z first layer, w cascade count
    glm::vec4 filter;          // x 1 / map size, y kernel (1 hard, 3 or 5 soft: the tent's texels), z bias
                               // (texels toward the light), w blend band (fraction of a cascade's depths)
    glm::vec4 fade;     // x, y: the fade's start and end (view depth; spot, point: distance); z 1 / range (point)
    glm::vec4 position; // xyz the light's position (spot, point)
};
static_assert(sizeof(ShadowGpu) == 480);

// GPU-ready reflection probe (std430, 48 bytes): shaders/probes.glsl's ProbeData, the array of its
// ProbeBlock (set 0, binding 10). The influence box (not grown), how to blend, and where its cube
// map was captured. FramePlan::probes holds every probe of the scene in extraction order, so
// ObjectGpu::probe and a deferred probe box's instance name the same entry.
struct ProbeGpu {
    glm::vec4 box_min_blend;      // xyz box min, w blend distance
    glm::vec4 box_max_projection; // xyz box max, w 1 = box projection
    glm::vec4 position_map;       // xyz the capture position (the cube's centre), w its environment map slot
};
static_assert(sizeof(ProbeGpu) == 48);

// Per-view constants (std140 uniform block): shaders/frame.glsl's ViewBlock (set 0, binding 5), a
// dynamic uniform buffer that each view binds at its own offset.
struct ViewConstants {
    glm::mat4 view;
    glm::mat4 projection;
    glm::mat4 view_projection;
    glm::mat4 inverse_view_projection;
    glm::vec4 eye_position; // xyz, w unused
    // Depth views (shadow casters): x how far casters move in along their normals (world units; per
    // unit of distance from the eye when z is 1: a perspective map's texels grow with distance),
    // y 1 / range when the view stores distance (a point light's cube face; 0: depth), w the
    // distance bias (world units). All 0 for the camera.
    glm::vec4 depth_params;
};
static_assert(sizeof(ViewConstants) == 288);

// Per-frame constants every view shares (std140 uniform block): shaders/frame.glsl's FrameBlock
// (set 0, binding 0).
struct FrameConstants {
    // The ambient light as spherical harmonics, packed as Unity packs them (render::pack_ambient_sh;
    // a plain colour is the constant term alone): what a surface facing n receives before any light.
    std::array<glm::vec4, 7> ambient_sh;
    glm::vec4 main_light_direction; // xyz direction *towards* the light, w = 1 when there is one
    glm::vec4 main_light_color;     // rgb colour times intensity
    glm::vec4 sky_zenith;           // rgb
    glm::vec4 sky_horizon;          // rgb
    glm::vec4 ground;               // rgb
    // x: the reflection intensity (Environment::reflection_intensity); y: 1 when the G-buffer
    // pass adds the reflection itself (deferred reflections "no support"; the CPU's copy is
    // FramePlan::reflections_in_gbuffer), 0 when the deferred reflections pass does (or in the
    // forward path, whose base pass always adds it); z: 1 when the tier box-projects probes; w: 1
    // when the tier blends probes.
    glm::vec4 reflections;
    // x: the main light's screen-space shadow layer + 1 (0: unshadowed, or no screen-space pass),
    // y: its FramePlan::shadows index, z: 1 when it casts shadows (with or without the pass).
    // The CPU's copy of z is FramePlan::main_light_shadow_kernel != 0.
    glm::vec4 main_light_shadow;
};
static_assert(sizeof(FrameConstants) == 224);

} // namespace engine::render
