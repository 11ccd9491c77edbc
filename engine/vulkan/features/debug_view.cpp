// The deferred debug views (Unity's scene view draw modes: albedo, specular, smoothness, normal,
// emission, depth, light overdraw, probe weights; the frame debugger's G-buffer targets): one
// full-screen pass shows a G-buffer target in place of the shaded image (deferred_debug.frag), so
// the forward phases and post do not run.
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {

void add_debug_view(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    if (plan.debug_view == render::DebugView::Shaded || !frame.board().has(board::kAlbedo)) return;
    std::vector<Access> accesses;
    add_gbuffer_inputs(frame.board(),
                       {GBufferInput::Depth, GBufferInput::Albedo, GBufferInput::Specular, GBufferInput::Normal,
                        GBufferInput::LightBuffer, GBufferInput::Overdraw, GBufferInput::Reflections},
                       accesses);
    accesses.push_back(color(frame.board().get(board::kOutput), VK_ATTACHMENT_LOAD_OP_DONT_CARE));
    frame.add_pass({"debug view", std::move(accesses)}, [](PassRecording& rec) {
        rec.draws.bind_pipeline(
            rec.backend.pipelines.deferred({.format = rec.frame.format,
                                            .shader = DeferredShader::Debug,
                                            .hdr = rec.plan.hdr,
                                            .layout = rec.layout,
                                            .view = static_cast<std::uint32_t>(rec.plan.debug_view)}));
        rec.draws.draw_fullscreen();
    });
}

} // namespace engine::vulkan
