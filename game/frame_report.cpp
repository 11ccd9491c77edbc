#include "frame_report.hpp"

#include <algorithm>

namespace game {

double median_after_first(const std::vector<double>& samples) {
    if (samples.empty()) return 0.0;
    if (samples.size() == 1) return samples.front();
    std::vector<double> rest(samples.begin() + 1, samples.end());
    std::sort(rest.begin(), rest.end());
    const std::size_t mid = rest.size() / 2;
    return rest.size() % 2 ? rest[mid] : 0.5 * (rest[mid - 1] + rest[mid]);
}

nlohmann::json make_frame_report(const engine::render::FramePlan& plan, const ReportContext& context) {
    using engine::render::pass_name;
    nlohmann::json by_pass = nlohmann::json::object();
    nlohmann::json passes = nlohmann::json::array();
    for (const engine::render::PassPlan& pass : plan.passes) {
        const std::string name(pass_name(pass.id));
        by_pass[name] = by_pass.value(name, 0) + static_cast<int>(pass.draws.size());
        passes.push_back(name);
    }
    nlohmann::json report;
    report["scene"] = context.scene;
    report["path"] = std::string(engine::render::path_name(plan.path));
    if (!plan.path_fallback_reason.empty()) report["pathFallbackReason"] = plan.path_fallback_reason;
    report["tier"] = context.tier;
    report["hdr"] = plan.hdr;
    report["width"] = context.width;
    report["height"] = context.height;
    report["device"] = context.device;
    report["passes"] = passes;
    report["drawCalls"] = {{"total", plan.draw_call_count()}, {"byPass", by_pass}};
    report["msaaSamples"] = plan.msaa_samples;
    report["instancing"] = context.instancing;
    report["view"] = context.view;
    if (!context.gbuffer_targets.empty()) {
        report["gbuffer"] = {{"targets", context.gbuffer_targets}, {"bitsPerPixel", context.gbuffer_bits_per_pixel}};
    }
    const engine::render::FrameStats& s = plan.stats;
    report["stats"] = {
        {"renderables", s.renderables},
        {"visibleObjects", s.visible_objects},
        {"queues",
         {{"gbuffer", s.gbuffer_objects},
          {"forward", s.forward_objects},
          {"forwardOpaque", s.forward_opaque_objects},
          {"transparent", s.transparent_objects}}},
        {"lights",
         {{"visible", s.visible_lights},
          {"directional", s.directional_lights},
          {"point", s.point_lights},
          {"spot", s.spot_lights},
          {"volumeBatches", s.light_volume_batches}}},
        {"reflectionProbes", s.visible_probes},
        {"batches", s.batches},
        {"batchedObjects", s.batched_objects},
    };
    // Frame-debugger style: one event per draw, in execution order.
    nlohmann::json events = nlohmann::json::array();
    for (const engine::render::PassPlan& pass : plan.passes) {
        for (const engine::render::DrawCommand& draw : pass.draws) {
            events.push_back({{"pass", std::string(pass_name(pass.id))},
                              {"mesh", std::string(engine::render::mesh_label(draw.mesh))},
                              {"meshId", draw.mesh},
                              {"material", draw.material},
                              {"light", draw.light == engine::render::kNoLight ? nlohmann::json(nullptr)
                                                                               : nlohmann::json(draw.light)},
                              {"instances", draw.instance_count},
                              {"batchedObjects", draw.batched_objects},
                              {"breakReason", std::string(engine::render::break_reason_name(draw.break_reason))}});
        }
    }
    report["events"] = std::move(events);
    report["validationEnabled"] = context.validation_enabled;
    report["validationErrors"] = context.validation_errors;
    report["timings"] = {
        {"frames", context.frame_ms.size()},
        {"cpuFrameMs", median_after_first(context.cpu_frame_ms)},
        {"frameMsMedian", median_after_first(context.frame_ms)},
    };
    return report;
}

} // namespace game
