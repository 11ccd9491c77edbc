#pragma once
// The engine's render tests' harness (no game/): a TestScene (test_scenes.hpp) rendered headless
// frame by frame exactly as the demo's run loop renders one (game/demo_app.cpp, run_demo): the
// meshes and textures uploaded, the quality tier and the view's settings resolved
// (render::QualitySettings, resolve_view_settings), the reflection probes captured by a
// vulkan::ProbeRenderer before each frame is planned, a render::FramePlanner's plan (cut by the
// frame debugger when asked), vulkan::Backend::render with validation on (the device of
// $ENGINE_DEVICE, headless_runs.hpp), the last frame captured. What the demo's report says of a
// frame, a test reads here from the plan itself and the backend's FrameResult.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/assets/image_io.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/render/quality_tiers.hpp"
#include "engine/vulkan/backend.hpp"
#include "test_scenes.hpp"

namespace engine::testing {

// What a run renders with; each field is the demo's flag of the same meaning (README, "The demo").
// Zero and nullopt mean "the tier's" (or the device's tier).
struct RenderSettings {
    std::uint32_t width = 160; // the render tests' size
    std::uint32_t height = 90;
    int frames = 1;
    int tier = 0;                              // --tier 1..3; 0: the device's
    std::optional<render::RenderingPath> path; // --path; nullopt: use-tier
    std::optional<bool> hdr;                   // --hdr
    std::optional<render::HdrFormat> hdr_format;
    int brdf = 0;                                           // 1..3
    int pixel_lights = 0;                                   // forward per-pixel lights
    int msaa = 0;                                           // forward MSAA samples
    std::optional<render::DeferredReflections> reflections; // the demo's R key: the tier's setting changed
    render::ShadowSwitch shadows = render::ShadowSwitch::Scene;
    std::optional<render::LightingMode> lighting;
    std::optional<render::DeferredPasses> deferred_passes; // --deferred-passes; nullopt: the tier's
    render::DebugView view = render::DebugView::Shaded;
    bool fxaa = false;
    int until_event = -1; // the frame debugger's cut: the frame up to this event; -1 = all of it
    int shown_probe = -1; // --show-probe
    int probe_mip = 0;
    bool instancing = true;
    bool dynamic_batching = true;
    // Frames (0-based) at whose start every reflection probe is captured again (the demo's F5).
    std::vector<int> recapture_probes_at;
    // --set NAME=VALUE: the features' declared settings (vulkan::declared_settings()) overridden;
    // the others are the tier's, as the demo resolves them.
    render::SettingValues settings;
};

// A frame that captured or prefiltered reflection probes (the demo report's "probeUpdates").
struct ProbeFrame {
    int frame = 0;
    std::uint32_t faces = 0;
    std::uint32_t prefilters = 0;
};

struct RenderRun {
    assets::RgbaImage image;    // the last frame
    render::FramePlan plan;     // the last frame's plan (the cut one under until_event)
    vulkan::FrameResult result; // the last frame as the backend recorded it
    int tier = 0;               // the active quality tier
    std::uint32_t validation_errors = 0;
    std::vector<ProbeFrame> probe_updates;
    vulkan::GBufferInfo gbuffer; // deferred frames: the G-buffer the last frame rendered into
    std::string device;
};

// Renders `scene` headless with a Backend of its own. Throws what the planner and the backend throw.
RenderRun render_scene(TestScene& scene, const RenderSettings& settings = {});
// open_test_scene(name_or_file), then the above.
RenderRun render_scene(const std::string& name_or_file, const RenderSettings& settings = {});

// Draw calls of the passes with this id (summed over views: the report's drawCalls.byPass).
std::size_t draws_in(const render::FramePlan& plan, render::PassId id);
// The plan's passes by id, in execution order (the report's "passes").
std::vector<render::PassId> pass_ids(const render::FramePlan& plan);

// One draw as the frame debugger lists it (the report's "events"): two runs that draw the same
// frame give equal lists.
struct FrameEvent {
    render::PassId pass{};
    std::uint32_t view = 0;
    render::MeshId mesh = 0;
    std::uint32_t material = 0;
    std::uint32_t light = 0;
    std::uint32_t instances = 0;
    std::uint32_t batched_objects = 0;
    render::BreakReason break_reason{};
    bool operator==(const FrameEvent&) const = default;
};
std::vector<FrameEvent> frame_events(const render::FramePlan& plan);

// Whether the backend drew depth view `view`'s map in this frame (the report's shadowPasses "drawn").
bool drew_depth_view(const vulkan::FrameResult& result, std::uint32_t view);

} // namespace engine::testing
