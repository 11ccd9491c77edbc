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
    report["objects"] = plan.objects.size();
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
