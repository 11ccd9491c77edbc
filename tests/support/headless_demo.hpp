#pragma once
// A headless run of the demo's own code (game/demo_app) as the render tests make it: validation on,
// 160x90, the device of $ENGINE_DEVICE (headless_runs.hpp). For tests that link game_demo.
#include <string>

#include "demo_options.hpp"
#include "headless_runs.hpp"

namespace engine::testing {

inline game::DemoOptions headless_demo(const std::string& scene, int frames = 1) {
    game::DemoOptions options;
    options.scene = scene;
    options.headless = true;
    options.width = 160;
    options.height = 90;
    options.frames = frames;
    options.validation = true;
    options.device = device_preference();
    return options;
}

} // namespace engine::testing
