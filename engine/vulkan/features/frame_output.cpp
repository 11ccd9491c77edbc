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
    // With a view rectangle the UI draws over the whole window, into an image of its own that the
    // scene is copied into; otherwise over the output itself.
    const bool windowed_view = setup.swapchain && setup.view_rect;
    const auto add_ui = [&](ResourceId under) {
        frame.add_pass({.name = "ui", .accesses = {color(under, VK_ATTACHMENT_LOAD_OP_LOAD)}, .renders = false},
                       [under](PassRecording& pass) {
                           pass.backend.ui->record(pass.cmd, pass.graph.image(under), pass.frame.slot.retired);
                           pass.draws.forget_bindings(); // ImGui bound pipelines and sets of its own
                       });
    };
    if (ui_before_copy && !windowed_view) add_ui(output);
    const auto add_capture = [&](ResourceId source, VkExtent2D extent) {
        frame.add_pass({.name = "capture", .accesses = {transfer_src(source)}, .renders = false, .host_reads = true},
                       [output = source, extent](PassRecording& pass) {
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
    };
    // With a view rectangle the capture is the scene, or the whole window when the UI belongs in it.
    const bool capture_window = windowed_view && ui && request.ui_in_capture;
    if (capture && !capture_window) add_capture(output, setup.output);
    if (ui && !ui_before_copy && !windowed_view) add_ui(output);

    ResourceId presented = output;
    if (windowed_view) {
        const VkExtent2D window_size = setup.swapchain->extent;
        presented = frame.create({.name = "window", .format = kOutputFormat, .extent = window_size});
        frame.add_pass(
            {.name = "view into window", .accesses = {transfer_src(output), transfer_dst(presented)}, .renders = false},
            [output, presented, rect = *setup.view_rect](PassRecording& pass) {
                // The window's background first, then (after the clear's writes) the scene into its rectangle.
                const VkImage window = pass.graph.handle(presented);
                const VkClearColorValue background{{0.06f, 0.06f, 0.07f, 1.0f}};
                const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                vkCmdClearColorImage(pass.cmd, window, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &background, 1, &range);
                VkImageMemoryBarrier2 cleared{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
                cleared.srcStageMask = cleared.dstStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
                cleared.srcAccessMask = cleared.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
                cleared.oldLayout = cleared.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
                cleared.image = window;
                cleared.subresourceRange = range;
                VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
                dependency.imageMemoryBarrierCount = 1;
                dependency.pImageMemoryBarriers = &cleared;
                vkCmdPipelineBarrier2(pass.cmd, &dependency);
                VkImageCopy copy{};
                copy.srcSubresource = copy.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                copy.dstOffset = {rect.offset.x, rect.offset.y, 0};
                copy.extent = {rect.extent.width, rect.extent.height, 1};
                vkCmdCopyImage(pass.cmd, pass.graph.handle(output), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, window,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
            });
        if (ui) add_ui(presented);
        if (capture && capture_window) add_capture(presented, window_size);
    }

    if (setup.swapchain) {
        // The acquire semaphore is waited at the blit stage: the swapchain image arrives there,
        // undefined, and leaves ready to present.
        const VkExtent2D dst = setup.swapchain->extent;
        const ResourceId target =
            frame.graph().import("swapchain image", setup.swapchain->image, VK_FORMAT_B8G8R8A8_UNORM, dst,
                                 {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE},
                                 {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
        frame.add_pass(
            {.name = "present blit", .accesses = {transfer_src(presented), transfer_dst(target)}, .renders = false},
            [output = presented, target, src = windowed_view ? setup.swapchain->extent : setup.output,
             dst](PassRecording& pass) {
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
