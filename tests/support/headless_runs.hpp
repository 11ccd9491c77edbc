#pragma once
// How every render test runs headless: validation on, a small size, and the device named by
// $ENGINE_DEVICE when it is set (a real GPU beside lavapipe). headless_demo.hpp does the same for
// runs of the demo's own code.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "engine/vulkan/backend.hpp"

namespace engine::testing {

inline const char* device_preference() {
    const char* device = std::getenv("ENGINE_DEVICE");
    return device ? device : "";
}

// A backend rendering offscreen into a width x height output.
inline vulkan::BackendOptions headless_backend(std::uint32_t width, std::uint32_t height) {
    vulkan::BackendOptions options;
    options.validation = true;
    options.width = width;
    options.height = height;
    options.device_preference = device_preference();
    return options;
}

} // namespace engine::testing
