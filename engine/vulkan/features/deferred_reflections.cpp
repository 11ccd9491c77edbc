// Deferred reflections (the plan's Reflections pass), Unity's way: into a reflection buffer
// (RGBA16F), the sky's map over every pixel where geometry was drawn (the pass's full-screen
// draw), then each visible probe's box in the frontend's order (larger first, more important
// later), blended over it by the probe's weight. It reads the surfaces and the depth (world
// positions) and tests the depth read-only: boxes draw behind the geometry. The lighting adds the
// buffer to RT3 as its first draw. Publishes "reflections"; nothing when the scene reflects
// nothing, and not in the emission and overdraw views (which show no reflections).
#include "engine/vulkan/features/features.hpp"

namespace engine::vulkan {
namespace {

void record_reflections(PassRecording& rec, const render::PassPlan& pass) {
    DrawRecorder& recorder = rec.draws;
    recorder.bind_view(pass.view);
    // The shader declares the draw's probe (read by the boxes, which set it): never unset.
    const std::uint32_t no_probe = 0;
    vkCmdPushConstants(rec.cmd, rec.layout, kDrawPushConstants.stageFlags, 0, sizeof(no_probe), &no_probe);
    const bool weights = rec.plan.debug_view == render::DebugView::ProbeWeights;
    for (const render::DrawCommand& draw : pass.draws) {
        if (draw.mesh == render::kFullscreenTriangle) {
            recorder.bind_pipeline(rec.backend.pipelines.deferred({.format = rec.frame.format,
                                                                   .shader = DeferredShader::SkyReflection,
                                                                   .hdr = rec.plan.hdr,
                                                                   .layout = rec.layout,
                                                                   .probe_weights = weights}));
        } else {
            // The box's probe (validate_plan: it exists), the draw's push constant for the shader.
            const std::uint32_t probe = draw.probe;
            recorder.bind_pipeline(rec.backend.pipelines.deferred({.format = rec.frame.format,
                                                                   .shader = DeferredShader::ProbeReflection,
                                                                   .hdr = rec.plan.hdr,
                                                                   .layout = rec.layout,
                                                                   .probe_weights = weights}));
            vkCmdPushConstants(rec.cmd, rec.layout, kDrawPushConstants.stageFlags, 0, sizeof(probe), &probe);
        }
        recorder.draw(pass, draw);
    }
}

} // namespace

void add_deferred_reflections(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    const render::PassPlan* pass = plan.find_pass(render::PassId::Reflections);
    if (!pass || plan.constants.reflections.x <= 0.0f || !frame.board().has(board::kAlbedo)) return;
    if (plan.debug_view == render::DebugView::LightOverdraw || plan.debug_view == render::DebugView::Emission) return;
    const Blackboard& published = frame.board();
    // Fused, the alpha gathers the boxes' cover from none (the sky fills the rest in the composite).
    const bool fused = plan.deferred_passes == render::DeferredPasses::Fused;
    const VkClearColorValue kBlack{{0.0f, 0.0f, 0.0f, fused ? 0.0f : 1.0f}};
    const ResourceId reflections = frame.create({"reflections", kHdrColorFormat}, std::string(board::kReflections));
    std::vector<Access> accesses;
    add_gbuffer_inputs(
        published, {GBufferInput::Depth, GBufferInput::Albedo, GBufferInput::Specular, GBufferInput::Normal}, accesses);
    const VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    accesses.push_back(depth_stencil(published.get(board::kDepth), Use::DepthReadStencilWrite, load,
                                     VK_ATTACHMENT_STORE_OP_NONE, load, VK_ATTACHMENT_STORE_OP_NONE));
    accesses.push_back(color(reflections, VK_ATTACHMENT_LOAD_OP_CLEAR, kBlack));
    frame.add_pass({"reflections", std::move(accesses)},
                   [pass](PassRecording& rec) { record_reflections(rec, *pass); });
}

} // namespace engine::vulkan
