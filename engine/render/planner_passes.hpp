#pragma once
// Internal to engine/render: how the planner's files (frame_planner.cpp, planner_lighting.cpp)
// append a pass to the plan.
#include <cstdint>

#include "engine/render/frame_plan.hpp"

namespace engine::render {

inline PassPlan& add_pass(FramePlan& plan, PassId id, std::uint32_t view = 0) {
    plan.passes.push_back(PassPlan{id, {}, view});
    return plan.passes.back();
}

// A pass of one full-screen triangle that reads no object (final, skybox, post).
inline void add_fullscreen_pass(FramePlan& plan, PassId id) {
    add_pass(plan, id).draws.push_back(DrawCommand{kFullscreenTriangle});
}

} // namespace engine::render
