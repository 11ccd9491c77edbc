#pragma once
// FramePlanner: ECS world -> FramePlan for one camera and the depth-only views planned with it
// (shadow cascades, spot maps, cube faces), the whole CPU frontend in order:
//   extract -> cull (every view, block by block) -> classify (+ forward pixel lights)
//   -> sort (one radix sort, every view's items) -> batch -> light volumes -> reflection probes
//   -> passes.
// Read-only over the registry; the planner keeps its scratch arrays between frames, so a steady
// scene plans without allocating. Nothing in the plan points back into the ECS.
#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/ecs/registry.hpp"
#include "engine/geometry/mesh_data.hpp"
#include "engine/render/batching.hpp"
#include "engine/render/depth_view.hpp"
#include "engine/render/extract.hpp"
#include "engine/render/forward_lights.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/render/light_volumes.hpp"
#include "engine/render/quality_tiers.hpp"
#include "engine/render/reflection_probes.hpp"
#include "engine/render/shadow_plan.hpp"
#include "engine/render/sky_ambient.hpp"
#include "engine/render/sort_key.hpp"
#include "engine/scene/material.hpp"

namespace engine::render {

// Scene-wide lighting that is not a component (Unity's Lighting window).
struct Environment {
    glm::vec3 ambient{0.2f}; // ambient light colour times intensity
    glm::vec3 sky_zenith{0.25f, 0.45f, 0.85f};
    glm::vec3 sky_horizon{0.75f, 0.8f, 0.9f};
    glm::vec3 ground{0.3f, 0.28f, 0.25f};
    // Environment reflections (the sky's prefiltered map and the probes' captures) on surfaces:
    // 1 = as captured, 0 = none.
    float reflection_intensity = 1.0f;
    // Unity's ambient source: "Skybox" (true) takes the ambient from the sky (spherical harmonics,
    // times sky_ambient_intensity); "Color" (false) is `ambient` alike from every direction.
    bool ambient_from_sky = false;
    float sky_ambient_intensity = 1.0f;
};

struct PlanRequest {
    ecs::Entity camera;          // must have Camera and WorldTransform
    float aspect = 16.0f / 9.0f; // output width / height
    ViewSettings view;           // resolve_view_settings(quality, camera, overrides)
    BatchingSettings batching;   // instancing off = exactly Unity's dynamic batching
    Environment environment;
    // At most kMaxViews - 1; depth_views[i] is FramePlan::views[1 + i]. More is an engine::Error.
    // The shadowed lights' views (view.shadows) follow them, as many as still fit.
    std::vector<DepthViewRequest> depth_views;
    // A reflection probe's capture: the plan is of this cube face (probe_capture.hpp) instead of
    // the camera (whose entity is then not read; set aspect 1), and objects reflect the sky, not
    // the probes (the first bounce). Use capture_view_settings() (quality_tiers.hpp) for `view`.
    struct Capture {
        glm::vec3 position{0.0f};
        std::uint32_t face = 0;
        float near_plane = 0.3f;
        float far_plane = 1000.0f;
    };
    std::optional<Capture> capture;
};

struct BaseKeyInputs; // frame_planner.cpp

// A depth view as the culling loop reads it, made once a frame from its DepthViewRequest.
struct DepthViewCull {
    CullPlanes planes;
    std::uint64_t key = 0;      // its view and pass fields (PassId::Shadows)
    glm::vec3 depth_axis{0.0f}; // forward / (far - near)
    float depth_offset = 0.0f;  // dot(eye, depth_axis) + near / (far - near)
};

class FramePlanner {
public:
    // Throws engine::Error when the camera lacks its components, the request has more than
    // kMaxViews - 1 depth views (or one whose far plane is not beyond its near plane), or a
    // renderable visible in some view names a material the table or a mesh the library does not
    // hold. WorldTransforms must be up to date (update_world_transforms).
    void plan(const ecs::Registry& registry, const scene::MaterialTable& materials, const geometry::MeshLibrary& meshes,
              const PlanRequest& request, FramePlan& out);

private:
    // Classify: the per-material tables before extraction (whose culling classifies the G-buffer
    // objects block by block), then the forward-lit objects' draws after it.
    void prepare_classify(const scene::MaterialTable& materials, const PlanRequest& request);
    void classify_forward_lit(const scene::MaterialTable& materials, const BaseKeyInputs& keys,
                              const PlanRequest& request);
    void add_geometry_pass(PassId pass, const geometry::MeshLibrary& meshes, const PlanRequest& request,
                           bool forward_lit, FramePlan& out);
    // The same for the items `range` (a part of the pass's sorted items).
    void add_geometry_pass(PassId pass, std::span<const DrawItem> range, const geometry::MeshLibrary& meshes,
                           const PlanRequest& request, bool forward_lit, FramePlan& out);
    // planner_decals.cpp: the G-buffer, split around the decals when the frame draws some, and
    // why the scene's decals are not drawn (empty when they are or there are none).
    void add_gbuffer_passes(const ViewInfo& view, const geometry::MeshLibrary& meshes, const PlanRequest& request,
                            FramePlan& out);
    std::string decals_not_drawn(const PlanRequest& request) const;
    // planner_lighting.cpp: the lights (with their LightInfo) and probes, the passes that shade.
    void write_lights_and_probes(const ViewSettings& view, FramePlan& out);
    // Fused (DeferredPasses): no sky draw (the composite reflects the sky), and no pass without boxes.
    void add_reflection_passes(const ViewInfo& view, bool fused, FramePlan& out);
    // With `composite`, the first full-screen batch (one shadowed light or up to kCompositeLights
    // unshadowed ones) is the composite's: its draw goes there (its first light named), not into
    // the Lights pass.
    void add_light_passes(const ViewInfo& view, LightingMode lighting, DrawCommand* composite, FramePlan& out);
    void add_screen_shadow_passes(FramePlan& out);
    // planner_depth_views.cpp: the depth views, their Shadows passes and the shadow map cache.
    void prepare_depth_views(const PlanRequest& request, FramePlan& out);
    void add_depth_view_pass(std::uint32_t view, const geometry::MeshLibrary& meshes, const PlanRequest& request,
                             FramePlan& out);

    ExtractedScene scene_;
    std::vector<std::uint32_t> visible_lights_;
    std::vector<std::uint32_t> light_slot_;           // LightSoa index -> FramePlan::lights index
    std::vector<std::uint32_t> forward_lit_;          // visible objects lit by forward passes
    ObjectLightLists forward_lights_;                 // rows follow forward_lit_
    std::vector<std::uint8_t> lights_affecting_;      // per renderable: per-pixel lights (forward)
    std::vector<std::uint8_t> attributes_per_vertex_; // per material
    std::vector<RenderQueue> material_queue_;         // per material
    std::vector<std::uint64_t> material_gbuffer_key_; // per material: its G-buffer keys' material part, 0 = none
    std::vector<std::uint64_t> material_shadow_key_;  // per material: its depth-view keys' part, or kNoShadowKey
    std::vector<DepthViewCull> depth_views_;          // views 1.. (empty: the camera only)
    ShadowPlan shadows_;                              // the shadowed lights' views follow the request's
    AmbientSh ambient_; // this frame's; the sky's projected again only when the sky changes
    std::optional<std::pair<std::array<glm::vec3, 3>, float>> ambient_sky_; // the sky it was projected from
    // Cached shadow maps: what last frame's spot and point views drew, per map kind and layer, so
    // a view whose light and casters are unchanged is not drawn again.
    struct CachedLayer {
        std::uint64_t light = 0, casters = 0;
        bool valid = false;
    };
    std::array<std::vector<CachedLayer>, kShadowMapKinds> cached_layers_;
    void update_map_cache(std::uint32_t view, const PassPlan* pass, FramePlan& out);
    std::vector<ObjectProbes> object_probes_; // per renderable (forward-lit ones are filled)
    bool capture_ = false;                    // this plan is a probe's capture: no probes sampled
    std::vector<DrawItem> items_;
    SortScratch sort_scratch_;
    LightVolumeSet volumes_;
    std::vector<std::uint32_t> visible_probes_;
    std::vector<std::uint32_t> probe_order_;
    std::vector<std::uint32_t> visible_decals_; // DecalSoa indices, in draw order
    std::uint32_t main_light_ = kNoLight;
};

// One-shot convenience for tests and tools: a fresh planner per call.
FramePlan plan_frame(const ecs::Registry& registry, const scene::MaterialTable& materials,
                     const geometry::MeshLibrary& meshes, const PlanRequest& request);

// The GPU form of a material (linear colours, mode as a number the shaders switch on).
MaterialGpu to_gpu(const scene::Material& material);

} // namespace engine::render
