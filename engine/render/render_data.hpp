#pragma once
// Render data: what extraction copies out of the ECS for one view, as plain structure-of-arrays.
// Nothing here points back into the ECS; indices are positions in these arrays. Each column's
// comment gives its bytes per element, so the memory a view costs can be read off the header.
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/scene/bounds.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/reflection_probe.hpp"

namespace engine::render {

// The camera of one view, in the form the frontend's systems need.
struct ViewInfo {
    glm::mat4 view{1.0f};       // world -> view (camera looks down -Z)
    glm::mat4 projection{1.0f}; // view -> Vulkan clip (depth 0..1, y flipped)
    glm::mat4 view_projection{1.0f};
    glm::vec3 position{0.0f};             // world
    glm::vec3 forward{0.0f, 0.0f, -1.0f}; // world, normalised
    float near_plane = 0.1f;
    float far_plane = 1000.0f;
    bool orthographic = false;
};

// Renderables (MeshRef + MaterialRef + WorldTransform), all of them before culling. Their model
// matrices are not here: extraction writes them once, already in the GPU's form, as the frame's
// ObjectGpu array (FramePlan::objects, index = renderable index), which draws then reference by
// index instead of copying (see extract.hpp).
// RenderableSoa::switches bits: MeshRef's renderer switches.
inline constexpr std::uint8_t kCastsShadows = 1;
inline constexpr std::uint8_t kReceivesShadows = 2;
inline constexpr std::uint8_t kReceivesDecals = 4;

struct RenderableSoa {
    std::vector<scene::Bounds> world_bounds; // 24 B, AABB in world space
    std::vector<std::uint32_t> mesh;         // 4 B, MeshLibrary index
    std::vector<std::uint32_t> material;     // 4 B, MaterialTable index
    std::vector<std::uint8_t> mirrored;      // 1 B, determinant < 0 (flips the winding)
    std::vector<std::uint8_t> switches;      // 1 B, kCastsShadows | kReceivesShadows | kReceivesDecals

    std::size_t size() const { return mesh.size(); }
    void clear();
    void reserve(std::size_t n);
};

// Lights. `color` already includes the intensity.
// A light's shadow settings (scene::Light's), as the shadow views and their sampling read them.
struct LightShadow {
    scene::ShadowMode mode = scene::ShadowMode::None;
    float strength = 1.0f;
    float bias = 0.05f;
    float normal_bias = 0.4f;
};

struct LightSoa {
    std::vector<scene::LightType> type;    // 1 B
    std::vector<glm::vec3> position;       // 12 B, world (point, spot)
    std::vector<glm::vec3> direction;      // 12 B, world, the way the light travels (directional, spot)
    std::vector<glm::vec3> color;          // 12 B, linear colour * intensity
    std::vector<float> range;              // 4 B (point, spot)
    std::vector<float> spot_angle_degrees; // 4 B, full cone angle (spot)
    std::vector<LightShadow> shadow;       // 16 B, the light's shadow settings

    std::size_t size() const { return type.size(); }
    void clear();
    void push_back(scene::LightType t, const glm::vec3& pos, const glm::vec3& dir, const glm::vec3& col, float r,
                   float spot_angle, const LightShadow& shadows = {});
};

// Reflection probes. `box` is the probe's influence box (not grown by the blend distance).
struct ProbeSoa {
    std::vector<scene::Bounds> box;           // 24 B, world AABB
    std::vector<int> importance;              // 4 B
    std::vector<float> blend_distance;        // 4 B
    std::vector<std::uint8_t> box_projection; // 1 B
    // Capture: the entity's world position (the cube's centre), its face size, near and far planes,
    // and when it is captured (engine/render/probe_capture.hpp).
    std::vector<glm::vec3> position;
    std::vector<std::uint32_t> resolution;
    std::vector<glm::vec2> clip_planes; // near, far
    std::vector<scene::ProbeType> type;
    std::vector<scene::ProbeRefresh> refresh;
    std::vector<scene::ProbeTimeSlicing> time_slicing;

    std::size_t size() const { return box.size(); }
    void clear();
};

// Decals (scene::Decal + WorldTransform), in extraction order: the order they are drawn in, so a
// later decal paints over an earlier one.
struct DecalSoa {
    std::vector<glm::mat4> world;          // 64 B, the box: the unit cube under this matrix
    std::vector<glm::vec4> color;          // 16 B, linear RGBA times opacity (alpha)
    std::vector<std::uint32_t> albedo_map; // 4 B, a texture slot (kFirstSceneTexture + id, kWhiteTexture)
    std::vector<std::uint32_t> normal_map; // 4 B, a texture slot, or kNoDecalNormalMap
    std::vector<glm::vec2> angle_fade;     // 8 B, degrees (scene::Decal::angle_fade)

    std::size_t size() const { return world.size(); }
    void clear();
};
inline constexpr std::uint32_t kNoDecalNormalMap = 0xFFFFFFFFu;

} // namespace engine::render
