// The planner's depth views (FramePlanner's members, split from frame_planner.cpp): the request's
// and the shadowed lights' views as FramePlan::views with what the culling loop needs of each,
// each view's Shadows pass, and the cache that keeps a spot or point map whose light and casters
// did not change.
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "engine/core/error.hpp"
#include "engine/render/culling.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/planner_passes.hpp"

namespace engine::render {
namespace {

// A depth view's constants: where it looks from (the view matrix's inverse translation) and its
// matrices, as the backend binds them.
ViewPlan depth_view_plan(const DepthViewRequest& request) {
    ViewPlan plan;
    plan.kind = ViewKind::Depth;
    plan.constants.view = request.view;
    plan.constants.projection = request.projection;
    plan.constants.view_projection = request.projection * request.view;
    plan.constants.inverse_view_projection = glm::inverse(plan.constants.view_projection);
    plan.constants.eye_position = glm::vec4(glm::vec3(glm::inverse(request.view)[3]), 1.0f);
    plan.near_plane = request.near_plane;
    plan.far_plane = request.far_plane;
    plan.orthographic = request.orthographic;
    plan.size = request.size;
    plan.layer = request.layer;
    plan.map = request.map;
    plan.stores_distance = request.stores_distance;
    plan.constants.depth_params =
        glm::vec4(request.normal_offset, request.stores_distance ? 1.0f / request.far_plane : 0.0f,
                  request.offset_grows_with_distance ? 1.0f : 0.0f, 0.0f);
    return plan;
}

// What the culling loop needs of depth view `view` (its FramePlan::views index). Its depth buckets
// span near..far, not 0..far as the camera's: a cascade's near plane is often pulled far back
// toward the light, so its casters would otherwise crowd into the few top buckets.
DepthViewCull depth_view_cull(const ViewPlan& plan, std::uint32_t view) {
    DepthViewCull cull;
    cull.planes = cull_planes(frustum_from_view_projection(plan.constants.view_projection));
    cull.key = key_layout::kView.encode(view) | key_layout::kPass.encode(static_cast<std::uint64_t>(PassId::Shadows));
    const glm::mat4 to_world = glm::inverse(plan.constants.view);
    const glm::vec3 forward = -glm::normalize(glm::vec3(to_world[2]));
    const float scale = 1.0f / (plan.far_plane - plan.near_plane);
    cull.depth_axis = forward * scale;
    cull.depth_offset = glm::dot(glm::vec3(plan.constants.eye_position), cull.depth_axis) + plan.near_plane * scale;
    return cull;
}

} // namespace

void FramePlanner::prepare_depth_views(const PlanRequest& request, FramePlan& out) {
    const std::size_t requested = request.depth_views.size();
    if (requested > kMaxViews - 1) {
        throw Error("frame plan", "the request has " + std::to_string(requested) + " depth views, but at most " +
                                      std::to_string(kMaxViews - 1) + " fit (kMaxViews = " + std::to_string(kMaxViews) +
                                      " views, the camera included)");
    }
    const std::size_t count = requested + shadows_.views.size();
    out.views.resize(1 + count);
    depth_views_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const DepthViewRequest& depth = i < requested ? request.depth_views[i] : shadows_.views[i - requested];
        if (!(depth.far_plane > depth.near_plane)) {
            throw Error("frame plan", "depth view " + std::to_string(i) + "'s far plane (" +
                                          std::to_string(depth.far_plane) + ") is not beyond its near plane (" +
                                          std::to_string(depth.near_plane) + ")");
        }
        out.views[1 + i] = depth_view_plan(depth);
        depth_views_[i] = depth_view_cull(out.views[1 + i], static_cast<std::uint32_t>(1 + i));
        // The view's own culling volume, when it has one (a cascade's slice, open toward the light).
        if (depth.cull_planes) {
            Frustum frustum{};
            std::copy(depth.cull_planes->begin(), depth.cull_planes->end(), frustum.planes);
            depth_views_[i].planes = cull_planes(frustum);
        }
    }
}

void FramePlanner::add_depth_view_pass(std::uint32_t view, const geometry::MeshLibrary& meshes,
                                       const PlanRequest& request, FramePlan& out) {
    const std::span<const DrawItem> range = pass_range(items_, view, PassId::Shadows);
    if (range.empty()) {
        update_map_cache(view, nullptr, out);
        return;
    }
    PassPlan& plan = add_pass(out, PassId::Shadows, view);
    // Depth only: no light limits (empty lights_affecting), no probes.
    BatchingInputs inputs{scene_.renderables,
                          meshes,
                          attributes_per_vertex_,
                          {},
                          {},
                          ids_fit_opaque_key(meshes.size(), attributes_per_vertex_.size())};
    BatchOutput output{plan.draws, out.objects, out.instances, out.batched_vertices, out.batched_indices};
    build_draws(range, inputs, request.batching, output);
    update_map_cache(view, &plan, out);
}

namespace {

// FNV-1a over raw bytes: a change detector for the shadow map cache, not a lookup key.
struct Fnv {
    std::uint64_t hash = 1469598103934665603ull;
    template <typename T>
    void add(const T& value) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
        for (std::size_t i = 0; i < sizeof(T); ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
    }
};

} // namespace

void FramePlanner::update_map_cache(std::uint32_t view, const PassPlan* pass, FramePlan& out) {
    ViewPlan& plan = out.views[view];
    if (plan.light == kNoLight || plan.map < kShadowMapIds || plan.map >= kShadowMapIds + kShadowMapKinds) return;
    const std::size_t kind = plan.map - kShadowMapIds;
    if (static_cast<ShadowMapKind>(kind) == ShadowMapKind::Cascades) return; // they follow the camera
    // The light's part: everything the view draws with (matrices, size, biases, what it stores).
    Fnv light;
    light.add(plan.constants.view_projection);
    light.add(plan.constants.depth_params);
    light.add(plan.size);
    // The casters' part: each draw's state and every object it covers, as drawn.
    Fnv casters;
    if (pass) {
        for (const DrawCommand& draw : pass->draws) {
            casters.add(draw.mesh);
            casters.add(draw.material);
            casters.add(draw.instance_count);
            casters.add(draw.mirrored);
            for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
                const ObjectGpu& object = out.objects[out.instances[draw.first_instance + i]];
                casters.add(object.model_rows);
                casters.add(object.material);
            }
            for (std::uint32_t i = 0; i < draw.index_count; ++i) {
                const geometry::Vertex& vertex =
                    out.batched_vertices[draw.vertex_offset + out.batched_indices[draw.first_index + i]];
                casters.add(vertex.position);
            }
        }
    }
    std::vector<CachedLayer>& layers = cached_layers_[kind];
    if (layers.size() <= plan.layer) layers.resize(plan.layer + 1);
    CachedLayer& cached = layers[plan.layer];
    plan.update = !cached.valid                    ? MapUpdate::First
                  : cached.light != light.hash     ? MapUpdate::LightChanged
                  : cached.casters != casters.hash ? MapUpdate::CastersChanged
                                                   : MapUpdate::Unchanged;
    cached = {light.hash, casters.hash, true};
}

} // namespace engine::render
