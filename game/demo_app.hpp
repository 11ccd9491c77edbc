#pragma once
// The demo's run loop: build the scene, plan each frame on the CPU, execute it on Vulkan, then
// write the screenshot and the frame report. Used by main.cpp and by the demo's tests
// (tests/game; tests/support/render_harness.hpp renders as this loop does, for the engine's tests).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "demo_controls.hpp"
#include "demo_options.hpp"
#include "engine/assets/image_io.hpp"
#include "engine/render/frame_plan.hpp"

namespace game {

struct DemoRun {
    nlohmann::json report;           // what --report writes
    engine::assets::RgbaImage image; // the last frame (always captured headless)
    std::uint32_t validation_errors = 0;
    engine::render::FramePlan plan; // the last frame's
};

// An action injected at a frame (0-based), handled exactly like a key press or a panel change.
struct ScriptedAction {
    int frame = 0;
    Action action;
};

// Throws engine::Error for bad input (unknown scene, impossible size, no usable device). A bad
// action during the run (a scene file that does not load) is reported in the report's "actions"
// and the run goes on with what it had.
DemoRun run_demo(const DemoOptions& options, const std::vector<ScriptedAction>& actions = {});

} // namespace game
