// Where a frame's output goes: the UI overlay (Dear ImGui) drawn over it, the capture copy to a
// host buffer (screenshots, tests) and the blit to the swapchain image. The UI is drawn before
// the copy when it belongs in the capture (or there is none), else after it, so screenshots show
// the scene alone. It records a render pass of its own (imgui_impl_vulkan 1.86 has no dynamic
// rendering), loading what the scene passes drew.
#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/ui_overlay.hpp"

namespace engine::vulkan {

void add_frame_output(FrameBuilder& frame) {
    const FrameSetup& setup = frame.setup();
    if (setup.probe_face) return;
    const FrameRequest& request = frame.request();
    const bool capture = request.capture;
    const bool ui = setup.ui;
    const bool ui_before_copy = ui && (request.ui_in_capture || !capture);
    const ResourceId output = frame.board().get(board::kOutput);
    const auto add_ui = [&] {
        frame.add_pass({.name = "ui", .accesses = {color(output, VK_ATTACHMENT_LOAD_OP_LOAD)}, .renders = false},
                       [output](PassRecording& pass) {
                           pass.backend.ui->record(pass.cmd, pass.graph.image(output), pass.frame.slot.retired);
                           pass.draws.forget_bindings(); // ImGui bound pipelines and sets of its own
                       });
    };
    if (ui_before_copy) add_ui();
    if (capture) {
        const VkExtent2D extent = setup.output;
        frame.add_pass({.name = "capture", .accesses = {transfer_src(output)}, .renders = false, .host_reads = true},
                       [output, extent](PassRecording& pass) {
                           Buffer& readback = pass.frame.slot.readback;
                           ensure_capacity(*pass.backend.context, readback,
                                           VkDeviceSize(extent.width) * extent.height * 4,
                                           VK_BUFFER_USAGE_TRANSFER_DST_BIT);
                           VkBufferImageCopy region{};
                           region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                           region.imageExtent = {extent.width, extent.height, 1};
                           vkCmdCopyImageToBuffer(pass.cmd, pass.graph.handle(output),
                                                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1, &region);
                       });
    }
    if (ui && !ui_before_copy) add_ui();

    if (setup.swapchain) {
        // The acquire semaphore is waited at the blit stage: the swapchain image arrives there,
        // undefined, and leaves ready to present.
        const VkExtent2D dst = setup.swapchain->extent;
        const ResourceId target =
            frame.graph().import("swapchain image", setup.swapchain->image, VK_FORMAT_B8G8R8A8_UNORM, dst,
                                 {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE},
                                 {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
        frame.add_pass(
            {.name = "present blit", .accesses = {transfer_src(output), transfer_dst(target)}, .renders = false},
            [output, target, src = setup.output, dst](PassRecording& pass) {
                VkImageBlit blit{};
                blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                blit.srcOffsets[1] = {static_cast<std::int32_t>(src.width), static_cast<std::int32_t>(src.height), 1};
                blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                blit.dstOffsets[1] = {static_cast<std::int32_t>(dst.width), static_cast<std::int32_t>(dst.height), 1};
                vkCmdBlitImage(pass.cmd, pass.graph.handle(output), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               pass.graph.handle(target), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                               VK_FILTER_LINEAR);
            });
    }
}

} // namespace engine::vulkan
