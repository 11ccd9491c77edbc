#pragma once
// The probe renderer: reflection probe captures for a game's frames. Before a frame is planned,
// the probes the scheduler names this frame (render::ProbeScheduler: baked and on-awake probes once, every-frame
// ones by their time slicing, any asked for again) have their faces planned as captures
// (render::PlanRequest::capture, from the frame's own request) and rendered, and are prefiltered
// when complete. Its own planner, so the frame's planner keeps its scratch and shadow caches.
// Public (no Vulkan type): a game calls update() once a frame, before planning it.
#include <cstdint>
#include <vector>

#include "engine/render/frame_planner.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/vulkan/backend.hpp"

namespace engine::vulkan {

struct ProbeUpdateStats {
    std::uint32_t faces = 0;      // faces captured this frame
    std::uint32_t prefilters = 0; // maps prefiltered this frame
    double ms = 0.0;              // wall time of both, their device work included (waited for), earlier frames' not
};

class ProbeRenderer {
public:
    ProbeUpdateStats update(const ecs::Registry& registry, const scene::MaterialTable& materials,
                            const geometry::MeshLibrary& meshes, const render::PlanRequest& frame, Backend& backend);
    // Capture the probe (extraction order) again, whole, on the next update; -1: every probe.
    void request_capture(int probe);
    void reset() { scheduler_.reset(); }
    const std::vector<render::ProbeUpdate>& last_updates() const { return updates_; }

private:
    render::ProbeScheduler scheduler_;
    bool recapture_all_ = false;
    render::ProbeSoa probes_;
    std::vector<render::ProbeUpdate> updates_;
    render::FramePlanner planner_;
    render::FramePlan plan_;
};

} // namespace engine::vulkan
