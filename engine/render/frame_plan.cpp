#include "engine/render/frame_plan.hpp"

namespace engine::render {

std::string_view pass_name(PassId pass) {
    switch (pass) {
        case PassId::Shadows:
            return "shadows";
        case PassId::GBuffer:
            return "gbuffer";
        case PassId::Reflections:
            return "reflections";
        case PassId::LightStencil:
            return "lightStencil";
        case PassId::Lights:
            return "lights";
        case PassId::Final:
            return "final";
        case PassId::Skybox:
            return "skybox";
        case PassId::ForwardBase:
            return "forwardBase";
        case PassId::ForwardAdd:
            return "forwardAdd";
        case PassId::ForwardOpaque:
            return "forwardOpaque";
        case PassId::Transparent:
            return "transparent";
        case PassId::Post:
            return "post";
        case PassId::Count:
            break;
    }
    return "unknown";
}

std::string_view path_name(RenderingPath path) { return path == RenderingPath::Deferred ? "deferred" : "forward"; }

std::string_view break_reason_name(BreakReason reason) {
    switch (reason) {
        case BreakReason::FirstInPass:
            return "first draw in pass";
        case BreakReason::DifferentMesh:
            return "different mesh";
        case BreakReason::DifferentMaterial:
            return "different material";
        case BreakReason::BatchingDisabled:
            return "batching disabled";
    }
    return "unknown";
}

std::size_t FramePlan::draw_call_count() const {
    std::size_t total = 0;
    for (const PassPlan& pass : passes) total += pass.draws.size();
    return total;
}

const PassPlan* FramePlan::find_pass(PassId id) const {
    for (const PassPlan& pass : passes) {
        if (pass.id == id) return &pass;
    }
    return nullptr;
}

} // namespace engine::render
