// The planner's lights and the passes that shade with them (FramePlanner's members, split from
// frame_planner.cpp): the frame's lights and probes as the GPU reads them with the CPU's record
// of each (FramePlan::light_info), the screen-space shadows, the deferred reflections and the
// light volumes or the tiled lighting (FramePlan::volume_lights).
#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/render/culling.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/planner_passes.hpp"
#include "engine/render/probe_capture.hpp"

namespace engine::render {
namespace {

LightGpu to_gpu(const LightSoa& lights, std::uint32_t i) {
    LightGpu gpu{};
    gpu.position_range = glm::vec4(lights.position[i], lights.range[i]);
    const float half_angle = glm::radians(std::clamp(lights.spot_angle_degrees[i], 1.0f, 179.0f) * 0.5f);
    gpu.direction_spot = glm::vec4(glm::normalize(lights.direction[i]), std::cos(half_angle));
    gpu.color_type = glm::vec4(lights.color[i], static_cast<float>(lights.type[i]));
    return gpu;
}

// An instance of a full-screen or volume draw: the model places the unit mesh; `material` carries
// the light (or probe) index the shader reads. Returns the instance's index.
std::uint32_t add_volume_instance(FramePlan& plan, const glm::mat4& model, std::uint32_t payload) {
    plan.instances.push_back(static_cast<std::uint32_t>(plan.objects.size()));
    plan.objects.push_back(make_object_gpu(model, payload));
    return static_cast<std::uint32_t>(plan.instances.size() - 1);
}

// A light volume's (or a tiled-lighting dispatch's) instance of light `light` (FramePlan::lights):
// its object's material names the light for the shaders, FramePlan::volume_lights for the CPU.
void add_light_instance(FramePlan& plan, const glm::mat4& model, std::uint32_t light) {
    add_volume_instance(plan, model, light);
    plan.volume_lights.push_back(light);
}

} // namespace

void FramePlanner::write_lights_and_probes(const ViewSettings& view, FramePlan& out) {
    // Lights the frame uses, in visible order; draws and volumes refer to their slot.
    const LightSoa& lights = scene_.lights;
    light_slot_.assign(lights.size(), kNoLight);
    for (const std::uint32_t light : visible_lights_) {
        light_slot_[light] = static_cast<std::uint32_t>(out.lights.size());
        out.lights.push_back(to_gpu(lights, light));
        out.lights.back().shadow = shadows_.light_shadow[light];
        out.lights.back().screen_layer = shadows_.screen_layer[light];
        // The same decisions for the CPU: the kind (LightGpu::color_type.w) and the shadow's
        // filter width (ShadowGpu::filter.y).
        LightInfo info;
        switch (lights.type[light]) {
            case scene::LightType::Directional:
                info.kind = LightKind::Directional;
                ++out.stats.directional_lights;
                break;
            case scene::LightType::Point:
                info.kind = LightKind::Point;
                ++out.stats.point_lights;
                break;
            case scene::LightType::Spot:
                info.kind = LightKind::Spot;
                ++out.stats.spot_lights;
                break;
        }
        const std::uint32_t shadow = shadows_.light_shadow[light];
        info.shadow_kernel = shadow == kNoShadow ? 0u : shadows_.kernel[shadow];
        out.light_info.push_back(info);
    }
    // Every probe, in extraction order (what ObjectGpu::probe and the probe boxes index); a
    // capture samples none.
    if (!capture_) {
        const ProbeSoa& probes = scene_.probes;
        for (std::uint32_t p = 0; p < probes.size(); ++p) {
            const std::uint32_t map = probe_map_slot(p);
            out.probes.push_back({glm::vec4(probes.box[p].min, probes.blend_distance[p]),
                                  glm::vec4(probes.box[p].max, probes.box_projection[p] ? 1.0f : 0.0f),
                                  glm::vec4(probes.position[p], map == kNoProbeMap ? -1.0f : float(map))});
        }
    }
    // The probe shown in place of the image, when it exists and has a map (else the image).
    out.shown_map = {};
    const int shown = view.shown_probe;
    if (shown >= 0 && static_cast<std::size_t>(shown) < out.probes.size() && out.probes[shown].position_map.w >= 0.0f) {
        out.shown_map = {ShownMap::Kind::EnvironmentMap, static_cast<std::uint32_t>(out.probes[shown].position_map.w),
                         std::min(view.shown_probe_mip, kProbeMipSteps)};
    }
}

void FramePlanner::add_screen_shadow_passes(FramePlan& out) {
    if (shadows_.screen_layers == 0) return;
    // One full-screen draw per shadowed directional light, in screen layer order.
    PassPlan& pass = add_pass(out, PassId::ScreenShadows);
    pass.draws.resize(shadows_.screen_layers, DrawCommand{kFullscreenTriangle});
    for (const std::uint32_t light : visible_lights_) {
        const std::uint32_t layer = shadows_.screen_layer[light];
        if (layer == kNoShadow) continue;
        pass.draws[layer].light = light_slot_[light];
        pass.draws[layer].break_reason = layer == 0 ? BreakReason::FirstInPass : BreakReason::DifferentLight;
    }
}

void FramePlanner::add_reflection_passes(const ViewInfo& view, bool fused, FramePlan& out) {
    // The sky's reflection first over everything, then each visible probe's grown box, larger
    // volumes first, more important ones later (they win). Fused, the boxes alone.
    PassPlan& pass = add_pass(out, PassId::Reflections);
    if (!fused) pass.draws.push_back(DrawCommand{kFullscreenTriangle});
    const ProbeSoa& probes = scene_.probes;
    const Frustum frustum = frustum_from_view_projection(view.view_projection);
    visible_probes_.clear();
    for (std::uint32_t p = 0; p < probes.size(); ++p) {
        const scene::Bounds grown = grown_box(probes, p);
        if (sphere_visible(frustum, grown.center(), glm::length(grown.half_extents()))) visible_probes_.push_back(p);
    }
    order_probes_for_deferred(probes, visible_probes_, probe_order_);
    for (const std::uint32_t p : probe_order_) {
        if (probe_map_slot(p) == kNoProbeMap) continue; // no map: the sky drawn first stands
        const scene::Bounds grown = grown_box(probes, p);
        // The unit cube spans [-0.5, 0.5]: scale it to the grown box. The draw names its probe
        // (FramePlan::probes), and so does its instance's material, for the shaders.
        const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), grown.center()), grown.max - grown.min);
        DrawCommand draw{kUnitCube};
        draw.first_instance = add_volume_instance(out, model, p);
        draw.probe = p;
        draw.break_reason = BreakReason::DifferentVolume;
        pass.draws.push_back(draw);
    }
    out.stats.visible_probes = static_cast<std::uint32_t>(probe_order_.size());
    if (pass.draws.empty()) out.passes.pop_back(); // fused, no box: the composite reflects the sky alone
}

void FramePlanner::add_light_passes(const ViewInfo& view, LightingMode lighting, DrawCommand* composite,
                                    FramePlan& out) {
    build_light_volumes(scene_.lights, visible_lights_, view, volumes_, shadows_.light_shadow);
    if (lighting == LightingMode::Tiled) {
        // Every unshadowed visible light, directional ones included, in one dispatch, in the
        // volumes' batch order (so an LDR pixel multiplies its lights in the volumes' order): its
        // instances name the lights as a light volume's do. Shadowed lights stay volumes.
        DrawCommand tiles{kFullscreenTriangle};
        tiles.first_instance = static_cast<std::uint32_t>(out.instances.size());
        tiles.first_volume_light = static_cast<std::uint32_t>(out.volume_lights.size());
        tiles.instance_count = 0;
        for (const LightVolumeBatch& batch : volumes_.batches) {
            if (batch.shadowed) continue;
            for (std::uint32_t v = batch.first; v < batch.first + batch.count; ++v) {
                add_light_instance(out, glm::mat4(1.0f), light_slot_[volumes_.volumes[v].light]);
                ++tiles.instance_count;
            }
        }
        tiles.batched_objects = tiles.instance_count;
        if (tiles.instance_count > 0) add_pass(out, PassId::LightTiles).draws.push_back(tiles);
        out.stats.tiled_lights = tiles.instance_count;
        std::erase_if(volumes_.batches, [](const LightVolumeBatch& batch) { return !batch.shadowed; });
    }
    out.stats.light_volume_batches = static_cast<std::uint32_t>(volumes_.batches.size());
    bool first = true;
    bool composite_has_light = false;
    for (const LightVolumeBatch& batch : volumes_.batches) {
        DrawCommand draw;
        draw.mesh = batch.kind == LightVolumeKind::FullScreen ? kFullscreenTriangle
                    : batch.kind == LightVolumeKind::Sphere   ? kLightSphere
                                                              : kLightPyramid;
        draw.first_instance = static_cast<std::uint32_t>(out.instances.size());
        draw.first_volume_light = static_cast<std::uint32_t>(out.volume_lights.size());
        draw.instance_count = batch.count;
        draw.batched_objects = batch.count;
        // The composite adds the first full-screen batch: one shadowed directional light, or up to
        // kCompositeLights unshadowed ones (each would be a full-screen pass of its own).
        const bool to_composite = composite && !composite_has_light && batch.kind == LightVolumeKind::FullScreen &&
                                  (batch.count == 1 || (!batch.shadowed && batch.count <= kCompositeLights));
        draw.break_reason = first || to_composite ? BreakReason::FirstInPass : BreakReason::DifferentVolume;
        first = first && to_composite;
        for (std::uint32_t v = batch.first; v < batch.first + batch.count; ++v) {
            const LightVolume& volume = volumes_.volumes[v];
            add_light_instance(out, volume.model, light_slot_[volume.light]);
        }
        // Volumes that don't cross the near plane first mark the pixels whose geometry lies inside
        // them, then shade only those; the others are shaded directly (back faces or full screen).
        draw.stencil_marked = batch.stencil;
        draw.shadowed = batch.shadowed;
        // A shadowed batch has one light: the shaders read it (and its shadows) as the draw's light.
        if (batch.shadowed) draw.light = light_slot_[volumes_.volumes[batch.first].light];
        if (to_composite) {
            // The composite reads the first light by index (with its shadows), the batch's others
            // from its instances.
            draw.light = light_slot_[volumes_.volumes[batch.first].light];
            *composite = draw;
            composite_has_light = true;
            continue;
        }
        if (batch.stencil) add_pass(out, PassId::LightStencil).draws.push_back(draw);
        add_pass(out, PassId::Lights).draws.push_back(draw);
    }
}

} // namespace engine::render
