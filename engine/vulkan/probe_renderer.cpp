#include "engine/vulkan/probe_renderer.hpp"

#include <chrono>

#include "engine/render/extract.hpp"

namespace engine::vulkan {

ProbeUpdateStats ProbeRenderer::update(const ecs::Registry& registry, const scene::MaterialTable& materials,
                                       const geometry::MeshLibrary& meshes, const render::PlanRequest& frame,
                                       Backend& backend) {
    ProbeUpdateStats stats;
    render::extract_probes(registry, probes_);
    if (recapture_all_) {
        for (std::uint32_t p = 0; p < probes_.size(); ++p) scheduler_.request_capture(p);
        recapture_all_ = false;
    }
    scheduler_.schedule(probes_, updates_);
    // A capture waits for the device, and so for the frames still in flight before it: waited for
    // here, outside the captures' time, so that it is their own.
    if (!updates_.empty()) backend.wait_idle();
    const auto started = std::chrono::steady_clock::now();
    for (const render::ProbeUpdate& update : updates_) {
        const std::uint32_t slot = render::probe_map_slot(update.probe);
        for (std::uint32_t face = 0; face < render::kCubeFaces; ++face) {
            if ((update.faces & (1u << face)) == 0) continue;
            render::PlanRequest request = frame;
            request.aspect = 1.0f;
            request.depth_views.clear();
            request.view = render::capture_view_settings(frame.view);
            request.capture =
                render::PlanRequest::Capture{probes_.position[update.probe], face, probes_.clip_planes[update.probe].x,
                                             probes_.clip_planes[update.probe].y};
            planner_.plan(registry, materials, meshes, request, plan_);
            backend.capture_probe_face(plan_, slot, face, probes_.resolution[update.probe]);
            ++stats.faces;
        }
        if (update.prefilter) {
            backend.prefilter_probe(slot);
            ++stats.prefilters;
        }
    }
    stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    return stats;
}

void ProbeRenderer::request_capture(int probe) {
    if (probe < 0) {
        recapture_all_ = true; // the probe count is known at the next update's extraction
    } else {
        scheduler_.request_capture(static_cast<std::uint32_t>(probe));
    }
}

} // namespace engine::vulkan
