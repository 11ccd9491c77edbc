#pragma once
// The frame report (--report): what was drawn, how, on which device, and how long it took.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/render/frame_plan.hpp"

namespace game {

struct ReportContext {
    std::string scene;
    int tier = 0;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::string device;
    std::uint32_t validation_errors = 0;
    bool validation_enabled = false;
    bool instancing = true;
    std::string view = "shaded";
    std::vector<std::string> gbuffer_targets; // deferred frames only
    int gbuffer_bits_per_pixel = 0;
    std::vector<double> frame_ms;     // wall time of each frame, GPU work included
    std::vector<double> cpu_frame_ms; // CPU time of each frame: planning plus command recording
};

// The median of the frames after the first (the first pays for pipeline and target creation);
// with a single frame, that frame.
double median_after_first(const std::vector<double>& samples);

nlohmann::json make_frame_report(const engine::render::FramePlan& plan, const ReportContext& context);

} // namespace game
