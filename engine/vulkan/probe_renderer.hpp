#pragma once
// Reflection probe captures for the demo's frames: before a frame is planned, the probes the
// scheduler names this frame (render::ProbeScheduler: baked and on-awake probes once, every-frame
// ones by their time slicing, any asked for again) have their faces planned as captures
// (render::PlanRequest::capture, from the frame's own request) and rendered, and are prefiltered
// when complete. Its own planner, so the frame's planner keeps its scratch and shadow caches.
#include <cstdint>
#include <vector>

#include "engine/render/frame_planner.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/vulkan/backend.hpp"

namespace game {

struct ProbeUpdateStats {
    std::uint32_t faces = 0;      // faces captured this frame
    std::uint32_t prefilters = 0; // maps prefiltered this frame
    double ms = 0.0;              // wall time of both, their device work included (waited for), earlier frames' not
};

class ProbeUpdater {
public:
    ProbeUpdateStats update(const engine::ecs::Registry& registry, const engine::scene::MaterialTable& materials,
                            const engine::geometry::MeshLibrary& meshes, const engine::render::PlanRequest& frame,
                            engine::vulkan::Backend& backend);
    // Capture the probe (extraction order) again, whole, on the next update; -1: every probe.
    void request_capture(int probe);
    void reset() { scheduler_.reset(); }
    const std::vector<engine::render::ProbeUpdate>& last_updates() const { return updates_; }

private:
    engine::render::ProbeScheduler scheduler_;
    bool recapture_all_ = false;
    engine::render::ProbeSoa probes_;
    std::vector<engine::render::ProbeUpdate> updates_;
    engine::render::FramePlanner planner_;
    engine::render::FramePlan plan_;
};

} // namespace game
