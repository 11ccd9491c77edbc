#pragma once

// The engine's two error channels:
//  - engine::Error (here) for bad input: a file, a scene, a flag. It is thrown, caught at a tool or
//    game boundary, and its message names what was wrong and where. engine::DeviceFailure, one
//    kind of it, is the GPU failing under a correct program (lost, or out of memory): the run
//    cannot go on, and the demo exits with its own code for it.
//  - ENGINE_ASSERT (engine/core/assert.hpp, included below) for programmer mistakes.

#include "engine/core/assert.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace engine {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;

    // Formats "where: what", e.g. Error("scene.json: node 12", "parent index 40 out of range").
    Error(std::string_view where, std::string_view what)
        : std::runtime_error(std::string(where).append(": ").append(what)) {}
};

// VK_ERROR_DEVICE_LOST, VK_ERROR_OUT_OF_DEVICE_MEMORY or VK_ERROR_OUT_OF_HOST_MEMORY from a call
// that was used correctly; the message names the call, the result and the place.
class DeviceFailure : public Error {
public:
    using Error::Error;
};

} // namespace engine
