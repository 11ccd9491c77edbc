// The forward path (Unity's forward rendering): every scene pass of the camera (forward base,
// forward add, sky, transparent) into the scene colour (the output in LDR, RGBA16F in HDR) with
// depth/stencil, in one rendering instance. MSAA (per tier) draws into multisampled colour and
// depth and resolves the colour as the pass ends; the device's nearest count at or below the
// tier's is used (lavapipe offers 1 and 4).
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {

void add_forward_shading(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    const Blackboard& published = frame.board();
    const ResourceId scene_color = published.get(plan.hdr ? board::kHdrColor : board::kOutput);
    const VkFormat scene_format = plan.hdr ? frame.setup().hdr_format : kOutputFormat;
    const VkSampleCountFlagBits samples = frame.setup().msaa_samples;
    // All zero: GPUs clear that fast (NVIDIA compresses a clear only of 0 or 1 in every channel),
    // and the sky draws over every pixel that geometry does not.
    constexpr VkClearColorValue kBlack{{0.0f, 0.0f, 0.0f, 0.0f}};
    Access target = color(scene_color, VK_ATTACHMENT_LOAD_OP_CLEAR, kBlack);
    ResourceId depth = published.get(board::kDepth);
    if (samples != VK_SAMPLE_COUNT_1_BIT) {
        const ResourceId msaa_color = frame.create({.name = "MSAA colour", .format = scene_format, .samples = samples});
        depth = frame.create(
            {.name = "MSAA depth + stencil", .format = frame.setup().depth_stencil_format, .samples = samples});
        // Only the resolved image is kept.
        target = color(msaa_color, VK_ATTACHMENT_LOAD_OP_CLEAR, kBlack, VK_ATTACHMENT_STORE_OP_DONT_CARE);
        target.resolve = scene_color;
    }
    const VkAttachmentLoadOp clear = VK_ATTACHMENT_LOAD_OP_CLEAR;
    const VkAttachmentStoreOp dont_care = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    std::vector<Access> accesses = {target,
                                    depth_stencil(depth, Use::DepthStencilWrite, clear, dont_care, clear, dont_care)};
    add_shadow_reads(published, accesses);
    frame.add_pass({"forward", std::move(accesses)}, [samples](PassRecording& rec) {
        for (const render::PassPlan& pass : rec.plan.passes) {
            if (rec.plan.views[pass.view].kind == render::ViewKind::Depth) continue;
            switch (pass.id) {
                case render::PassId::Post:
                case render::PassId::Depth:
                case render::PassId::ScreenShadows:
                    break;
                default:
                    record_forward_draws(rec, pass, samples);
            }
        }
    });
}

} // namespace engine::vulkan
