// Shadow maps (and every depth view): each view draws its casters depth only into its layer of a
// depth map; views naming the same map share one image (a 2D array, one layer each). One pass per
// view, also for a view with nothing to draw: its layer is cleared, so the lighting never samples
// last frame's depths. The spot and point maps are persistent: a cached view whose layer the
// image still holds loads it and draws nothing. Publishes "shadow map K" per ShadowMapKind (what
// the lighting samples) and each depth view's map; FrameRequest::capture_depth_view copies one
// view's layer back to the host. With the screen-space pass, every directional light's cascades
// are the same layers: a later light's are drawn just before its screen-space pass collects them
// (add_collected_cascades), as Unity renders, collects and releases one light's map at a time.
#include <algorithm>

#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {
namespace {

struct ViewMap {
    std::uint32_t id, size, layers;
    ResourceId resource = kNoResource;
    std::string name;
    bool cached_kind = false; // spot and point maps: persistent, their views maybe cached
};

// Whether a cached view's layer is kept from an earlier frame: its map kind's image has the same
// shape as last frame's, was part of it, and the graph holds what was written into the layer.
// Records that the layer will hold its map after this frame either way (kept or drawn).
bool keeps_map_layer(FrameHistory& history, const RenderGraph& graph, const render::ViewPlan& view,
                     const std::string& name, std::uint32_t layer_count) {
    FrameHistory::HeldMap& held = history.held_maps.at(view.map - render::kShadowMapIds);
    const std::uint64_t now = history.frames_declared;
    const bool continuous = held.last_frame == now || held.last_frame + 1 == now;
    if (held.size != view.size || held.layer_count != layer_count || !continuous) {
        held = {view.size, layer_count, now, std::vector<bool>(layer_count, false)};
    }
    held.last_frame = now;
    const bool kept = view.cached() && held.layers.at(view.layer) && graph.holds(name, view.layer);
    held.layers[view.layer] = true;
    return kept;
}

std::vector<ViewMap> depth_maps(const FrameSetup& setup, const render::FramePlan& plan) {
    std::vector<ViewMap> maps;
    const std::uint32_t max_size = setup.max_image_size;
    for (std::uint32_t v = 1; v < plan.views.size(); ++v) {
        const render::ViewPlan& view = plan.views[v];
        if (view.kind != render::ViewKind::Depth) continue;
        if (view.size == 0 || view.size > max_size) {
            throw Error("backend: depth view " + std::to_string(v) + " has a " + std::to_string(view.size) +
                        " texel map (1 to " + std::to_string(max_size) + ")");
        }
        auto found = std::find_if(maps.begin(), maps.end(), [&](const ViewMap& m) { return m.id == view.map; });
        if (found == maps.end()) {
            maps.push_back({view.map, view.size, view.layer + 1});
        } else if (found->size != view.size) {
            throw Error("backend: depth views of map " + std::to_string(view.map) + " have sizes " +
                        std::to_string(found->size) + " and " + std::to_string(view.size));
        } else {
            found->layers = std::max(found->layers, view.layer + 1);
        }
    }
    return maps;
}

// The frame debugger's look at a shadow map: the view's layer copied to a host buffer.
void add_depth_capture(FrameBuilder& frame, std::uint32_t view) {
    const render::FramePlan& plan = frame.plan();
    const ResourceId map = view < plan.views.size() ? frame.board().find(board::depth_view_map(view)) : kNoResource;
    if (map == kNoResource) {
        throw Error("backend: FrameRequest::capture_depth_view names view " + std::to_string(view) +
                    ", which is not a depth view this plan draws");
    }
    const std::uint32_t layer = plan.views[view].layer;
    const std::uint32_t size = plan.views[view].size;
    const VkDeviceSize texel_bytes = frame.setup().depth_map_format == VK_FORMAT_D32_SFLOAT ? 4 : 2;
    frame.declared().depth_capture_extent = {size, size};
    frame.declared().depth_capture_format = frame.setup().depth_map_format;
    Access source = transfer_src(map);
    source.first_layer = layer;
    source.layer_count = 1;
    frame.add_pass({.name = "capture depth view", .accesses = {source}, .renders = false, .host_reads = true},
                   [map, layer, size, texel_bytes](PassRecording& pass) {
                       Buffer& readback = pass.frame.slot.depth_readback;
                       ensure_capacity(*pass.backend.context, readback, VkDeviceSize(size) * size * texel_bytes,
                                       VK_BUFFER_USAGE_TRANSFER_DST_BIT);
                       VkBufferImageCopy region{};
                       region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, layer, 1};
                       region.imageExtent = {size, size, 1};
                       vkCmdCopyImageToBuffer(pass.cmd, pass.graph.handle(map), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                              readback.handle(), 1, &region);
                   });
}

constexpr std::uint32_t kCascadeMap =
    render::kShadowMapIds + static_cast<std::uint32_t>(render::ShadowMapKind::Cascades);

// With the screen-space pass every directional light's cascades are the same layers
// (shadow_plan.cpp).
bool shares_cascade_layers(const render::FramePlan& plan, std::uint32_t v) {
    return plan.screen_space_shadows && plan.views[v].map == kCascadeMap;
}

// Whether view v is a cascade of a light the screen-space pass collects after the first: drawn
// just before that light's collection (add_collected_cascades), not with the other maps.
bool collected_later(const render::FramePlan& plan, std::uint32_t v) {
    if (!shares_cascade_layers(plan, v)) return false;
    const render::PassPlan* collect = plan.find_pass(render::PassId::ScreenShadows);
    return collect && !collect->draws.empty() && plan.views[v].light != collect->draws.front().light;
}

void record_depth_view(PassRecording& rec, std::uint32_t view) {
    const render::ViewPlan& plan = rec.plan.views[view];
    // Orthographic views are cascades (their casters toward the light are clamped); perspective
    // ones spot maps, or point faces when they store distance.
    const DepthTarget target = plan.stores_distance ? DepthTarget::DistanceMap
                               : plan.orthographic  ? DepthTarget::ClampedMap
                                                    : DepthTarget::Map;
    for (const render::PassPlan& pass : rec.plan.passes) {
        if (pass.view == view) record_depth_draws(rec, pass, target);
    }
}

// Depth view v's pass into its layer of `map` (keep: a cached layer the image still holds, loaded
// and not drawn), and the frame debugger's copy of the layer right after it when asked.
void add_depth_view_pass(FrameBuilder& frame, std::uint32_t v, ResourceId map, bool keep) {
    const render::ViewPlan& view = frame.plan().views[v];
    Access target =
        depth_stencil(map, Use::DepthStencilWrite, keep ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR,
                      VK_ATTACHMENT_STORE_OP_STORE, VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    target.first_layer = view.layer;
    target.layer_count = 1;
    if (!keep) frame.declared().drawn_depth_views.push_back(v);
    frame.add_pass({"depth view " + std::to_string(v), {target}}, [v, keep](PassRecording& rec) {
        if (!keep) record_depth_view(rec, v);
    });
    if (frame.request().capture_depth_view == v) add_depth_capture(frame, v);
}

} // namespace

void add_shadow_maps(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    std::vector<ViewMap> maps = depth_maps(frame.setup(), plan);
    for (ViewMap& map : maps) {
        // A shadow map is sampled as an array (shaders/shadows.glsl), however many layers it has.
        const bool shadow_map =
            map.id >= render::kShadowMapIds && map.id < render::kShadowMapIds + render::kShadowMapKinds;
        map.cached_kind =
            shadow_map && map.id - render::kShadowMapIds != static_cast<std::uint32_t>(render::ShadowMapKind::Cascades);
        map.name =
            shadow_map ? board::shadow_map(map.id - render::kShadowMapIds) : "depth map " + std::to_string(map.id);
        map.resource = frame.create({.name = map.name,
                                     .format = frame.setup().depth_map_format,
                                     .shape = map.layers > 1 || shadow_map ? ImageShape::Array2D : ImageShape::Image2D,
                                     .extent = {map.size, map.size},
                                     .layers = map.layers,
                                     .persistent = map.cached_kind},
                                    shadow_map ? map.name : std::string());
    }
    // A frame debugger's cut inside a shadow pass shows that view's layer: a later light's cascades,
    // past the cut, would clear it.
    const bool cut_in_shadows = plan.shown_map.kind == render::ShownMap::Kind::DepthView;
    for (std::uint32_t v = 1; v < plan.views.size(); ++v) {
        const render::ViewPlan& view = plan.views[v];
        if (view.kind != render::ViewKind::Depth) continue;
        const ViewMap& map =
            *std::find_if(maps.begin(), maps.end(), [&](const ViewMap& m) { return m.id == view.map; });
        frame.board().put(board::depth_view_map(v), map.resource);
        if (cut_in_shadows && shares_cascade_layers(plan, v) && v > plan.shown_map.index) continue;
        if (collected_later(plan, v)) continue;
        const bool keep =
            map.cached_kind && keeps_map_layer(frame.history(), frame.graph(), view, map.name, map.layers);
        add_depth_view_pass(frame, v, map.resource, keep);
    }
    // A capture is declared after its view's pass; one of a view this plan does not draw fails.
    const std::optional<std::uint32_t> capture = frame.request().capture_depth_view;
    if (capture && (*capture >= plan.views.size() || plan.views[*capture].kind != render::ViewKind::Depth)) {
        add_depth_capture(frame, *capture);
    }
}

void add_collected_cascades(FrameBuilder& frame, std::uint32_t light) {
    const render::FramePlan& plan = frame.plan();
    for (std::uint32_t v = 1; v < plan.views.size(); ++v) {
        if (plan.views[v].light != light || !collected_later(plan, v)) continue;
        add_depth_view_pass(frame, v, frame.board().get(board::depth_view_map(v)), false);
    }
}

void add_shadow_reads(const Blackboard& published, std::vector<Access>& accesses) {
    for (std::uint32_t kind = 0; kind < render::kShadowMapKinds; ++kind) {
        const ResourceId map = published.find(board::shadow_map(kind));
        accesses.push_back(
            sampled_or(map, Dummy::DepthArray).at(kShadowSet, kShadowMapsBinding, Filter::ShadowCompare).element(kind));
    }
    const ResourceId screen = published.find(board::kScreenShadows);
    accesses.push_back(sampled_or(screen, Dummy::Array2D).at(kShadowSet, kScreenShadowsBinding));
}

} // namespace engine::vulkan
