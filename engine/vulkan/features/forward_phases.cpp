// The deferred frame after its lights, as Unity's deferred path ends: in LDR the final decode of
// the light buffer (-log2, where geometry was drawn) into the output (fused: the composite pass
// did it, and this pass loads the output), then the sky, the
// forward-only opaque objects and the transparent ones, lit by the forward shaders over the
// G-buffer's depth; in HDR those straight into RT3 (the scene colour). With FXAA in LDR they draw
// into "ldr colour" for the post pass. A frame that drew no G-buffer (an empty scene) clears the
// depth and the colour here and has no light buffer to decode. Not run under a debug view.
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {
namespace {

void record_final(PassRecording& rec, const render::PassPlan& pass) {
    rec.draws.bind_view(pass.view);
    rec.draws.bind_pass_sets(); // the light buffer (a forward draw before it may have bound textures)
    rec.draws.bind_pipeline(rec.backend.pipelines.deferred(
        {.format = rec.frame.format, .shader = DeferredShader::Final, .hdr = false, .layout = rec.layout}));
    for (std::size_t i = 0; i < pass.draws.size(); ++i) rec.draws.draw_fullscreen();
}

} // namespace

void add_forward_phases(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    Blackboard& published = frame.board();
    const bool after_gbuffer = published.has(board::kAlbedo);
    if (after_gbuffer && plan.debug_view != render::DebugView::Shaded) return;
    const bool hdr = plan.hdr;
    // All zero: GPUs clear that fast (NVIDIA compresses a clear only of 0 or 1 in every channel),
    // and the sky draws over every pixel that geometry does not.
    constexpr VkClearColorValue kBlack{{0.0f, 0.0f, 0.0f, 0.0f}};
    const VkAttachmentLoadOp clear = VK_ATTACHMENT_LOAD_OP_CLEAR;
    const VkAttachmentLoadOp load = after_gbuffer ? VK_ATTACHMENT_LOAD_OP_LOAD : clear;
    // Without FXAA, LDR draws straight into the output; with it, into the LDR colour first. The
    // depth is writable again (forward opaque objects write it) and not needed after this pass.
    ResourceId ldr_target = published.get(board::kOutput);
    // Fused, the composite drew the lit surfaces and the sky into the LDR target first
    // (deferred_lighting.cpp): this pass is left with the forward objects, if any.
    const bool composited = after_gbuffer && composite_pass_runs(plan);
    const auto draws_in = [&plan](render::PassId id) {
        const render::PassPlan* pass = plan.find_pass(id);
        return pass && !pass->draws.empty();
    };
    if (composited && !draws_in(render::PassId::ForwardOpaque) && !draws_in(render::PassId::Transparent)) return;
    if (plan.fxaa && !hdr) {
        ldr_target = composited
                         ? published.get(board::kLdrColor)
                         : frame.create({"LDR colour before FXAA", kOutputFormat}, std::string(board::kLdrColor));
    }
    std::vector<Access> accesses = {
        depth_stencil(published.get(board::kDepth), Use::DepthStencilWrite, load, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                      after_gbuffer ? VK_ATTACHMENT_LOAD_OP_DONT_CARE : clear, VK_ATTACHMENT_STORE_OP_DONT_CARE)};
    add_shadow_reads(published, accesses);
    if (hdr) {
        accesses.push_back(color(published.get(board::kLightBuffer), load, kBlack));
    } else {
        if (after_gbuffer && !composited) add_gbuffer_inputs(published, {GBufferInput::LightBuffer}, accesses);
        accesses.push_back(color(ldr_target, composited ? VK_ATTACHMENT_LOAD_OP_LOAD : clear, kBlack));
    }
    frame.add_pass({"forward phases", std::move(accesses)}, [composited](PassRecording& rec) {
        for (const render::PassPlan& pass : rec.plan.passes) {
            switch (pass.id) {
                case render::PassId::Final: // composited: the composite's draw, recorded in its pass
                    if (!composited) record_final(rec, pass);
                    break;
                case render::PassId::Skybox: // composited: drawn in the composite's pass
                    if (!composited) record_forward_draws(rec, pass);
                    break;
                case render::PassId::ForwardOpaque:
                case render::PassId::Transparent:
                    record_forward_draws(rec, pass);
                    break;
                default:
                    break;
            }
        }
    });
}

} // namespace engine::vulkan
