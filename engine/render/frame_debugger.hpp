#pragma once
// Unity's frame debugger's core feature on the frame plan: render the frame only up to a chosen
// event. The plan is data, so this is a cut of its draws, not backend state.
#include <cstddef>

#include "engine/render/frame_plan.hpp"

namespace engine::render {

// The plan as it stands after draw `last_event` (0-based, counted over every pass's draws in
// execution order: the report's "events"). Later draws are dropped, with two exceptions that make
// what was drawn visible: the LDR final decode and the HDR post resolve stay whole (they present
// the light buffer or scene colour as far as it got). A cut inside the G-buffer pass shows the
// albedo target as stored (RT0), which is what the G-buffer draws write, as Unity's frame debugger
// shows the active render target, unless the plan already shows another view (a target the user
// picked). A cut inside a shadow map's pass or the screen-space shadows shows that map layer
// (FramePlan::shown_map). An event at or past the last one gives the whole plan.
FramePlan plan_until_event(const FramePlan& plan, std::size_t last_event);

} // namespace engine::render
