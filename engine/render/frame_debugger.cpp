#include "engine/render/frame_debugger.hpp"

namespace engine::render {
namespace {

// Passes that only present what the passes before them wrote.
bool presents(PassId id) { return id == PassId::Final || id == PassId::Post; }

} // namespace

FramePlan plan_until_event(const FramePlan& plan, std::size_t last_event) {
    FramePlan cut = plan;
    std::size_t seen = 0;
    bool past = false;
    for (PassPlan& pass : cut.passes) {
        if (past) {
            if (!presents(pass.id)) pass.draws.clear();
            continue;
        }
        if (seen + pass.draws.size() <= last_event) {
            seen += pass.draws.size();
            continue;
        }
        // The event is this pass's draw (last_event - seen): keep the draws up to it.
        pass.draws.resize(last_event + 1 - seen);
        const bool in_gbuffer =
            (pass.id == PassId::GBuffer || pass.id == PassId::Decals || pass.id == PassId::GBufferNoDecals) &&
            cut.path == RenderingPath::Deferred;
        if (in_gbuffer && cut.debug_view == DebugView::Shaded) cut.debug_view = DebugView::Rt0Rgb;
        // Inside a shadow map or the screen-space shadows: that map, as far as it got.
        if (pass.id == PassId::Shadows) cut.shown_map = {ShownMap::Kind::DepthView, pass.view};
        if (pass.id == PassId::ScreenShadows) {
            cut.shown_map = {ShownMap::Kind::ScreenShadows, static_cast<std::uint32_t>(last_event - seen)};
        }
        past = true;
    }
    return cut;
}

} // namespace engine::render
