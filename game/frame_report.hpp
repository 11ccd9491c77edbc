#pragma once
// The frame report (--report): what was drawn, how, on which device, and how long it took.
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/render/feature_settings.hpp"
#include "engine/render/frame_plan.hpp"

namespace game {

struct ReportContext {
    std::string scene;
    int tier = 0;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::string device;
    // The editor (--edit): the selected entity's name (nullopt: none) and every command run, with
    // whether it was applied or why not.
    bool editing = false;
    std::optional<std::string> selection;
    nlohmann::json edits = nlohmann::json::array();
    std::vector<std::string> stale_probes; // baked probes the edits made out of date, by name
    std::string device_type;               // engine::vulkan::DeviceIdentity
    std::string device_driver;
    std::string device_vulkan_version;
    std::uint32_t validation_errors = 0;
    std::string device_profile;                               // the device profile laid over the device (empty: none)
    nlohmann::json device_limits = nlohmann::json::object();  // engine::vulkan::DeviceLimits, by report name
    std::map<std::string, std::uint32_t> validation_warnings; // by message id
    bool validation_enabled = false;
    bool instancing = true;
    std::string view = "shaded";
    int until_event = -1;                     // the frame debugger's cut; the plan reported is the cut one
    std::vector<std::string> gbuffer_targets; // deferred frames only
    int gbuffer_bits_per_pixel = 0;
    std::vector<double> frame_ms;     // wall time of each frame, GPU work included
    std::vector<double> cpu_frame_ms; // CPU time of each frame: planning plus command recording
    std::vector<double> gpu_frame_ms; // GPU time (timestamp queries) of the frames that reported one
    // GPU time per backend pass ("gbuffer", "lighting", ...) over those frames, in first-seen order.
    std::vector<std::pair<std::string, std::vector<double>>> gpu_pass_ms;
    bool gpu_timestamps = false; // the device writes timestamps at all
    // The last frame as the backend recorded it (engine::vulkan::FrameResult).
    std::uint64_t triangles = 0;
    std::uint64_t vertices = 0;
    std::uint32_t set_pass_calls = 0; // pipeline binds
    std::uint64_t render_target_bytes = 0;
    // After the last frame: the process's resident memory (0: unknown) and the backend's device
    // memory (BackendStats::device_bytes, device_allocations).
    std::uint64_t resident_bytes = 0;
    std::uint64_t peak_resident_bytes = 0; // the most the process has had resident (0: unknown)
    std::int64_t device_bytes = 0;
    std::int64_t device_allocations = 0;
    std::int64_t device_used_bytes = 0; // of device_bytes, what buffers and images hold
    // BackendStats' budget: VK_EXT_memory_budget's, else the device-local heaps' size.
    std::int64_t budget_bytes = 0;
    std::int64_t budget_usage_bytes = 0;
    bool budget_from_extension = false;
    std::vector<std::uint32_t> drawn_depth_views;     // the depth views whose maps the backend drew
    nlohmann::json actions = nlohmann::json::array(); // switches applied during the run (key, panel, script)
    // The frames that captured or prefiltered reflection probes: frame, faces, prefilters and ms
    // (wall time of both, the device's work waited for).
    nlohmann::json probe_updates = nlohmann::json::array();
    nlohmann::json resources = nlohmann::json::array(); // DemoOptions::resource_sample_every's samples
    // The declarations of the plan's feature settings, for their types (report "settings").
    std::vector<engine::render::SettingDecl> setting_decls;
};

// One draw as the frame debugger and the report show it.
struct FrameEvent {
    std::string_view pass;
    std::string_view mesh; // "mesh" for library meshes, else the built-in draw's name
    std::uint32_t mesh_id = 0;
    std::uint32_t material = 0;
    std::uint32_t light = engine::render::kNoLight;
    std::uint32_t instances = 1;
    std::uint32_t batched_objects = 1;
    std::string_view break_reason; // why it was not merged with the draw before it
};
FrameEvent describe_draw(const engine::render::PassPlan& pass, const engine::render::DrawCommand& draw);

// Draw calls per pass name, in execution order (a pass that runs twice is counted once, summed).
std::vector<std::pair<std::string_view, int>> draw_calls_by_pass(const engine::render::FramePlan& plan);

// The median of the frames after the first (the first pays for pipeline and target creation);
// with a single frame, that frame.
double median_after_first(const std::vector<double>& samples);

// The report's "schemaVersion". Raised when a field changes type or meaning (adding one does not).
// 1: the reports before it had one; timings.gpuFrameMs was a string "n/a" without timestamps.
// 2: timings.gpuFrameMs is a number or null; stats.triangles, vertices, setPassCalls and
//    renderTargetBytes; timings.byPass (GPU ms per backend pass, median after the first frame).
inline constexpr int kReportSchemaVersion = 2;

// The frame's resolved feature settings (FramePlan::settings) as {name: value}: bools as true /
// false, ints as integers, floats as numbers (a value without a declaration as a number).
nlohmann::json settings_report(const engine::render::SettingValues& values,
                               std::span<const engine::render::SettingDecl> decls);

nlohmann::json make_frame_report(const engine::render::FramePlan& plan, const ReportContext& context);

} // namespace game
