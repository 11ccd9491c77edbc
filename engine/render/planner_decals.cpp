// The deferred path's G-buffer passes and its decals (frame_planner.hpp): the objects that
// receive decals, then one box draw per visible decal, then the objects that receive none, which
// so cover whatever the decals painted behind them.
#include <algorithm>

#include <glm/matrix.hpp>

#include "engine/render/batching.hpp"
#include "engine/render/culling.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/planner_passes.hpp"

namespace engine::render {
namespace {

// The decals feature's switch (its declaration lives with the feature, engine/vulkan/features/
// decals.cpp). A plan made without the declarations (a test's, a tool's) draws them.
bool decals_enabled(const SettingValues& settings) {
    return !settings.has("decals.enabled") || settings.get_bool("decals.enabled");
}

const scene::Bounds kUnitCubeBounds{glm::vec3(-0.5f), glm::vec3(0.5f)};

} // namespace

std::string FramePlanner::decals_not_drawn(const PlanRequest& request) const {
    if (scene_.decals.size() == 0) return {};
    if (request.view.path != RenderingPath::Deferred) {
        return "the forward path draws no decals: deferred decals paint the G-buffer, which only the deferred path has";
    }
    if (!decals_enabled(request.view.settings)) return "decals.enabled is off";
    return {};
}

void FramePlanner::add_gbuffer_passes(const ViewInfo& view, const geometry::MeshLibrary& meshes,
                                      const PlanRequest& request, FramePlan& out) {
    const std::span<const DrawItem> sorted = pass_range(items_, 0, PassId::GBuffer);
    visible_decals_.clear();
    if (out.decals_not_drawn.empty()) {
        const Frustum frustum = frustum_from_view_projection(view.view_projection);
        for (std::uint32_t d = 0; d < scene_.decals.size(); ++d) {
            const scene::Bounds box = scene::transform_bounds(kUnitCubeBounds, scene_.decals.world[d]);
            if (sphere_visible(frustum, box.center(), glm::length(box.half_extents()))) visible_decals_.push_back(d);
        }
    }
    // The receivers first: the decals project onto the depth they leave.
    const auto first = items_.begin() + (sorted.data() - items_.data());
    const auto receivers_end =
        visible_decals_.empty()
            ? first + static_cast<std::ptrdiff_t>(sorted.size())
            : std::stable_partition(first, first + static_cast<std::ptrdiff_t>(sorted.size()),
                                    [&](const DrawItem& item) {
                                        return (scene_.renderables.switches[item.index] & kReceivesDecals) != 0;
                                    });
    const std::span<const DrawItem> receivers(sorted.data(), static_cast<std::size_t>(receivers_end - first));
    const std::span<const DrawItem> others = sorted.subspan(receivers.size());
    add_geometry_pass(PassId::GBuffer, receivers, meshes, request, false, out);
    if (visible_decals_.empty() || receivers.empty()) {
        // Nothing receives them in view: the rest is the G-buffer as usual.
        if (!others.empty()) add_geometry_pass(PassId::GBuffer, others, meshes, request, false, out);
        return;
    }

    // One draw per decal, in scene order (a later one paints over an earlier one): the unit cube
    // under the decal's matrix, its material (colour, maps) appended to the plan's.
    const DecalSoa& decals = scene_.decals;
    PassPlan& pass = add_pass(out, PassId::Decals);
    for (const std::uint32_t d : visible_decals_) {
        MaterialGpu material{};
        material.albedo = decals.color[d];
        material.emission = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f); // the normal map's scale
        material.albedo_texture = decals.albedo_map[d];
        const bool normal_map = decals.normal_map[d] != kNoDecalNormalMap;
        material.normal_texture = normal_map ? decals.normal_map[d] : kFlatNormalTexture;
        const auto material_index = static_cast<std::uint32_t>(out.materials.size());
        out.materials.push_back(material);

        DrawCommand draw{kUnitCube};
        draw.material = material_index;
        draw.first_instance = static_cast<std::uint32_t>(out.instances.size());
        out.instances.push_back(static_cast<std::uint32_t>(out.objects.size()));
        out.objects.push_back(make_object_gpu(decals.world[d], material_index));
        draw.mirrored = glm::determinant(glm::mat3(decals.world[d])) < 0.0f;
        draw.break_reason = pass.draws.empty() ? BreakReason::FirstInPass : BreakReason::DifferentMaterial;
        draw.decal = static_cast<std::uint32_t>(out.decals.size());
        out.decals.push_back(DecalInfo{decals.angle_fade[d].x, decals.angle_fade[d].y, normal_map});
        pass.draws.push_back(draw);
    }
    out.stats.visible_decals = static_cast<std::uint32_t>(visible_decals_.size());
    if (!others.empty()) add_geometry_pass(PassId::GBufferNoDecals, others, meshes, request, false, out);
}

} // namespace engine::render
