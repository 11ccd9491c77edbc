// The presenter: a frame's life on the device. Frame slots (command buffer, fence, per-frame
// buffers, timestamp queries), recording the frame's commands around the passes (the pass scopes'
// labels and timestamps, the UI overlay, the capture copy, the blit to the swapchain image), then
// acquire, submit, present and capture in render(). The passes themselves are in
// deferred_passes.cpp and forward_passes.cpp.
#include <array>
#include <chrono>
#include <cstring>

#include "engine/platform/window.hpp"
#include "engine/vulkan/backend_impl.hpp"
#include "engine/vulkan/ui_overlay.hpp"

namespace engine::vulkan {

void Backend::Impl::create_frame_slots() {
    VkDevice device = context->device;
    std::uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context->physical_device, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(context->physical_device, &family_count, families.data());
    timestamp_bits = context->queue_family < family_count ? families[context->queue_family].timestampValidBits : 0;
    for (FrameSlot& frame : frames) {
        if (timestamp_bits > 0) {
            VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
            query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
            query_info.queryCount = 2 + 2 * kMaxTimedPasses;
            VK_CHECK(vkCreateQueryPool(device, &query_info, nullptr, frame.timestamps.replace(device)));
        }
        VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pool_info.queueFamilyIndex = context->queue_family;
        VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, frame.pool.replace(device)));
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = frame.pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &frame.cmd));
        VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VK_CHECK(vkCreateFence(device, &fence_info, nullptr, frame.fence.replace(device)));
        VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VK_CHECK(vkCreateSemaphore(device, &semaphore_info, nullptr, frame.image_acquired.replace(device)));

        const std::array<VkDescriptorSetLayout, kSetsPerFrame> layouts = {scene_set_layout,    post_set_layout,
                                                                          post_set_layout,     deferred_set_layout,
                                                                          deferred_set_layout, deferred_set_layout};
        std::array<VkDescriptorSet, kSetsPerFrame> sets{};
        VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        set_alloc.descriptorPool = descriptor_pool;
        set_alloc.descriptorSetCount = static_cast<std::uint32_t>(layouts.size());
        set_alloc.pSetLayouts = layouts.data();
        VK_CHECK(vkAllocateDescriptorSets(device, &set_alloc, sets.data()));
        frame.scene_set = sets[0];
        frame.post_set = sets[1];
        frame.ldr_set = sets[2];
        frame.light_inputs = sets[3];
        frame.final_inputs = sets[4];
        frame.debug_inputs = sets[5];
        frame.constants = Buffer(*context, sizeof(render::FrameConstants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    }
}

void Backend::Impl::read_timestamps(FrameSlot& frame) {
    if (!frame.timestamps_written) return;
    frame.timestamps_written = false;
    const auto count = static_cast<std::uint32_t>(2 + 2 * frame.pass_names.size());
    std::array<std::uint64_t, 2 + 2 * kMaxTimedPasses> ticks{};
    // The slot's fence has signalled, so the results are there: no WAIT flag, nothing blocks.
    const VkResult got =
        vkGetQueryPoolResults(context->device, frame.timestamps, 0, count, count * sizeof(std::uint64_t), ticks.data(),
                              sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT);
    if (got == VK_NOT_READY) return;
    VK_CHECK(got);
    const std::uint64_t mask = timestamp_bits >= 64 ? ~0ull : (1ull << timestamp_bits) - 1;
    const double ms_per_tick = double(context->properties.limits.timestampPeriod) * 1e-6;
    const auto elapsed_ms = [&](std::size_t begin, std::size_t end) {
        return double(((ticks[end] & mask) - (ticks[begin] & mask)) & mask) * ms_per_tick;
    };
    last_gpu_ms = elapsed_ms(0, 1);
    last_pass_ms.clear();
    for (std::size_t i = 0; i < frame.pass_names.size(); ++i) {
        last_pass_ms.push_back({frame.pass_names[i], elapsed_ms(2 + 2 * i, 3 + 2 * i)});
    }
}

void Backend::Impl::begin_pass(VkCommandBuffer cmd, const char* name) {
    context->begin_label(cmd, name);
    if (!recording || !recording->timestamps || recording->pass_names.size() >= kMaxTimedPasses) return;
    const auto query = static_cast<std::uint32_t>(2 + 2 * recording->pass_names.size());
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, recording->timestamps, query);
    recording->pass_names.push_back(name);
    timing_pass = true;
}

void Backend::Impl::end_pass(VkCommandBuffer cmd) {
    if (timing_pass) {
        const auto query = static_cast<std::uint32_t>(1 + 2 * recording->pass_names.size());
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, recording->timestamps, query);
        timing_pass = false;
    }
    context->end_label(cmd);
}

void Backend::Impl::record(FrameSlot& frame, const render::FramePlan& plan, const FrameRequest& request,
                           std::optional<std::uint32_t> swapchain_image) {
    VkCommandBuffer cmd = frame.cmd;
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    const VkExtent2D extent = targets.extent;
    const bool capture = request.capture;
    recording = &frame;
    frame.pass_names.clear();
    if (frame.timestamps) {
        vkCmdResetQueryPool(cmd, frame.timestamps, 0, 2 + 2 * kMaxTimedPasses);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, frame.timestamps, 0);
    }
    // The UI is drawn before the capture copy when it belongs in the capture (or there is none),
    // else after it, so screenshots show the scene alone.
    const bool ui = request.draw_ui && this->ui;
    const bool ui_before_copy = ui && (request.ui_in_capture || !capture);

    // Both paths leave the output written, as a colour attachment.
    if (plan.path == render::RenderingPath::Deferred) {
        record_deferred(cmd, frame, plan);
    } else {
        record_forward(cmd, frame, plan);
    }
    if (ui_before_copy) {
        // Loading the output reads what the scene passes wrote.
        transition_image(cmd, targets.output.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        const PassScope scope(*this, cmd, "ui");
        this->ui->record(cmd, targets.output, frame.retired);
    }

    transition_image(cmd, targets.output.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT);

    if (capture) {
        const PassScope scope(*this, cmd, "capture");
        ensure_capacity(*context, frame.readback, VkDeviceSize(extent.width) * extent.height * 4,
                        VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, targets.output.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               frame.readback.handle(), 1, &region);
        VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        to_host.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.memoryBarrierCount = 1;
        dependency.pMemoryBarriers = &to_host;
        vkCmdPipelineBarrier2(cmd, &dependency);
    }
    if (ui && !ui_before_copy) {
        transition_image(cmd, targets.output.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        {
            const PassScope scope(*this, cmd, "ui");
            this->ui->record(cmd, targets.output, frame.retired);
        }
        transition_image(cmd, targets.output.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    }

    if (swapchain_image) {
        const PassScope scope(*this, cmd, "present blit");
        const VkImage target = swapchain->image(*swapchain_image);
        // The acquire semaphore is waited at the blit stage, so the transition's source scope is that stage.
        transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, 0,
                         VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkExtent2D dst = swapchain->extent();
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        blit.srcOffsets[1] = {static_cast<std::int32_t>(extent.width), static_cast<std::int32_t>(extent.height), 1};
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        blit.dstOffsets[1] = {static_cast<std::int32_t>(dst.width), static_cast<std::int32_t>(dst.height), 1};
        vkCmdBlitImage(cmd, targets.output.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
        transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_NONE, 0);
    }
    if (frame.timestamps) {
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, frame.timestamps, 1);
        frame.timestamps_written = true;
    }
    VK_CHECK(vkEndCommandBuffer(cmd));
}

FrameResult Backend::Impl::render(const render::FramePlan& plan, const FrameRequest& request) {
    FrameSlot& frame = frames[frame_index];
    VkDevice device = context->device;
    if (frame.in_flight) {
        VK_CHECK(vkWaitForFences(device, 1, frame.fence.address(), VK_TRUE, UINT64_MAX));
        frame.in_flight = false;
    }
    read_timestamps(frame);
    frame.retired.release_all(); // everything retired into this slot is now unused by the GPU

    const auto started = std::chrono::steady_clock::now();
    if (shader_watcher && started >= next_shader_poll) {
        next_shader_poll = started + kShaderPollInterval;
        reload_changed_shaders();
    }
    VkExtent2D extent = headless_extent;
    std::optional<std::uint32_t> image_index;
    if (swapchain) {
        const platform::Extent size = options.window->framebuffer_size();
        if (size.width == 0 || size.height == 0) return {}; // minimised: nothing to draw into
        const bool resized = options.window->take_resized();
        if (resized || size.width != swapchain->extent().width || size.height != swapchain->extent().height) {
            swapchain->recreate({size.width, size.height});
        }
        std::uint32_t index = 0;
        const VkResult acquired = vkAcquireNextImageKHR(device, swapchain->handle(), UINT64_MAX, frame.image_acquired,
                                                        VK_NULL_HANDLE, &index);
        if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
            swapchain->recreate({size.width, size.height});
            return {}; // the semaphore was not signalled; try again next frame
        }
        if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);
        image_index = index;
        extent = swapchain->extent();
    }

    const bool deferred = plan.path == render::RenderingPath::Deferred;
    if (deferred && !deferred_unsupported.empty()) {
        throw Error("backend: a deferred frame plan on a device that cannot run it: " + deferred_unsupported);
    }
    debug_view = plan.debug_view;
    fxaa = plan.fxaa;
    ensure_targets(extent, deferred);
    upload_plan_data(frame, plan);
    write_descriptors(frame, plan);
    counters = {};
    record(frame, plan, request, image_index);

    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = frame.cmd;
    VkSemaphoreSubmitInfo wait_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait_info.semaphore = frame.image_acquired;
    wait_info.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;
    VkSemaphoreSubmitInfo signal_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    if (image_index) {
        signal_info.semaphore = swapchain->present_semaphore(*image_index);
        signal_info.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        submit.waitSemaphoreInfoCount = 1;
        submit.pWaitSemaphoreInfos = &wait_info;
        submit.signalSemaphoreInfoCount = 1;
        submit.pSignalSemaphoreInfos = &signal_info;
    }
    VK_CHECK(vkResetFences(device, 1, frame.fence.address()));
    VK_CHECK(vkQueueSubmit2(context->queue, 1, &submit, frame.fence));
    frame.in_flight = true;
    FrameResult result;
    result.rendered = true;
    result.triangles = counters.triangles;
    result.vertices = counters.vertices;
    result.pipeline_binds = counters.pipeline_binds;
    result.render_target_bytes = render_target_bytes();
    result.cpu_record_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();

    if (image_index) {
        const VkSemaphore wait = swapchain->present_semaphore(*image_index);
        const VkSwapchainKHR handle = swapchain->handle();
        VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
        present.waitSemaphoreCount = 1;
        present.pWaitSemaphores = &wait;
        present.swapchainCount = 1;
        present.pSwapchains = &handle;
        present.pImageIndices = &*image_index;
        const VkResult presented = vkQueuePresentKHR(context->queue, &present);
        if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
            const platform::Extent size = options.window->framebuffer_size();
            if (size.width && size.height) swapchain->recreate({size.width, size.height});
        } else {
            VK_CHECK(presented);
        }
    }

    if (request.capture) {
        VK_CHECK(vkWaitForFences(device, 1, frame.fence.address(), VK_TRUE, UINT64_MAX));
        frame.in_flight = false;
        read_timestamps(frame);
        captured.width = extent.width;
        captured.height = extent.height;
        const std::size_t bytes = std::size_t(extent.width) * extent.height * 4;
        const auto* source = static_cast<const std::uint8_t*>(frame.readback.mapped());
        captured.pixels.assign(source, source + bytes);
    }
    frame_index = (frame_index + 1) % kFramesInFlight;
    result.gpu_ms = last_gpu_ms;
    result.gpu_pass_ms = last_pass_ms;
    return result;
}

} // namespace engine::vulkan
