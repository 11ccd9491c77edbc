// The camera's depth before the screen-space shadows read it (the plan's Depth pass): the forward
// path's pre-pass of its opaque and cutout objects (into the single-sampled depth, which the
// forward pass then clears), or the deferred path's forward-only opaque objects after the
// G-buffer (kept: the forward opaque pass draws them again where their depth equals).
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {

void add_camera_depth(FrameBuilder& frame) {
    if (!frame.plan().find_pass(render::PassId::Depth)) return;
    const bool after_gbuffer = frame.board().has(board::kAlbedo);
    const VkAttachmentLoadOp load = after_gbuffer ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
    frame.add_pass({"depth",
                    {depth_stencil(frame.board().get(board::kDepth), Use::DepthStencilWrite, load,
                                   VK_ATTACHMENT_STORE_OP_STORE, load, VK_ATTACHMENT_STORE_OP_STORE)}},
                   [](PassRecording& rec) {
                       for (const render::PassPlan& pass : rec.plan.passes) {
                           if (pass.id == render::PassId::Depth) record_depth_draws(rec, pass, DepthTarget::Camera);
                       }
                   });
}

} // namespace engine::vulkan
