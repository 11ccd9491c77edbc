#pragma once
// The demo's run loop: build the scene, plan each frame on the CPU, execute it on Vulkan, then
// write the screenshot and the frame report. Used by main.cpp and by the render tests alike.
#include <cstdint>

#include <nlohmann/json.hpp>

#include "demo_options.hpp"
#include "engine/assets/image_io.hpp"

namespace game {

struct DemoRun {
    nlohmann::json report;           // what --report writes
    engine::assets::RgbaImage image; // the last frame (always captured headless)
    std::uint32_t validation_errors = 0;
};

// Throws engine::Error for bad input (unknown scene, impossible size, no usable device).
DemoRun run_demo(const DemoOptions& options);

} // namespace game
