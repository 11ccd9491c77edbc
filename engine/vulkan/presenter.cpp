// The presenter: a frame's life on the device. Frame slots (command buffer, fence, per-frame
// buffers, timestamp queries), recording the frame's commands around the passes (the pass scopes'
// labels and timestamps, the UI overlay, the capture copy, the blit to the swapchain image), then
// acquire, submit, present and capture in render(). The passes themselves are the features'
// (frame_features.hpp, features/).
#include <array>
#include <chrono>
#include <cstring>

#include "engine/platform/window.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/vulkan/frame_features.hpp"
#include "engine/vulkan/ui_overlay.hpp"

namespace engine::vulkan {

void Backend::Impl::create_frame_slots() {
    timestamp_bits = context->timestamp_valid_bits;
    for (FrameSlot& frame : frames) create_frame_slot(frame);
    create_frame_slot(capture_slot);
}

void Backend::Impl::create_frame_slot(FrameSlot& frame) {
    VkDevice device = context->device;
    if (timestamp_bits > 0) {
        VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
        query_info.queryCount = 2 + 2 * kMaxTimedPasses;
        VK_CHECK(vkCreateQueryPool(device, &query_info, nullptr, frame.timestamps.replace(device)));
    }
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    // The slot's one command buffer is reset with its pool (cheaper than one buffer at a time).
    pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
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

    frame.descriptors = DescriptorAllocator(device);
    frame.constants = Buffer(*context, sizeof(render::FrameConstants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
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

namespace {

// Each graph pass of a frame gets a debug-utils label around it (RenderDoc, validation messages)
// and, up to kMaxTimedPasses a frame, a timestamp pair (FrameResult::gpu_pass_ms), written into
// the recording frame slot's queries.
class PassTimer final : public PassObserver {
public:
    PassTimer(Context& context, FrameSlot& slot) : context_(context), slot_(slot) {}
    void begin(VkCommandBuffer cmd, const std::string& name) override {
        context_.begin_label(cmd, name.c_str());
        if (!slot_.timestamps || slot_.pass_names.size() >= kMaxTimedPasses) return;
        const auto query = static_cast<std::uint32_t>(2 + 2 * slot_.pass_names.size());
        // Bottom of the pipe: written once every earlier command is done, as ALL_COMMANDS would be
        // (which the vendors' best practices flag), so a pass's time excludes the one before it.
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, slot_.timestamps, query);
        slot_.pass_names.push_back(name);
        timing_ = true;
    }
    void end(VkCommandBuffer cmd) override {
        if (timing_) {
            const auto query = static_cast<std::uint32_t>(1 + 2 * slot_.pass_names.size());
            vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, slot_.timestamps, query);
            timing_ = false;
        }
        context_.end_label(cmd);
    }

private:
    Context& context_;
    FrameSlot& slot_;
    bool timing_ = false; // the open pass wrote a begin timestamp
};

} // namespace

PipelineFormat Backend::Impl::pipeline_format(const render::FramePlan& plan) const {
    if (plan.brdf < 1 || plan.brdf > 3) {
        throw Error("backend: the frame plan asks for BRDF" + std::to_string(plan.brdf) + " (1, 2 or 3)");
    }
    PipelineFormat format;
    format.brdf = static_cast<std::uint32_t>(plan.brdf);
    const auto& sh = plan.constants.ambient_sh;
    format.ambient_harmonics = false;
    for (std::size_t i = 0; i < sh.size(); ++i) {
        const glm::vec4 varying = i < 3 ? glm::vec4(sh[i].x, sh[i].y, sh[i].z, 0.0f) : sh[i];
        format.ambient_harmonics = format.ambient_harmonics || varying != glm::vec4(0.0f);
    }
    if (plan.hdr && plan.hdr_format == render::HdrFormat::Rg11B10F) {
        if (!caps.compact_hdr) {
            throw Error("backend: the frame plan asks for an R11G11B10F HDR colour, which device '" +
                        std::string(context->properties.deviceName) + "' cannot blend, sample and store");
        }
        format.hdr_format = kCompactHdrColorFormat;
    }
    return format;
}

void Backend::Impl::record(FrameRecording& recording, RenderGraph& frame_graph, const render::FramePlan& plan,
                           const FrameRequest& request, std::optional<std::uint32_t> swapchain_image) {
    // The frame as a graph: its images and passes, declared, ordered, with their barriers derived
    // (render_graph.hpp); then the images are made (or reused) and the descriptor sets written, all
    // before the command buffer binds any of them.
    FrameSlot& frame = recording.slot;
    frame_graph.begin_frame(recording.output);
    FrameSetup setup;
    setup.output = recording.output;
    setup.depth_stencil_format = context->depth_stencil_format;
    setup.depth_map_format = context->depth_map_format_for(plan.shadow_maps_32bit);
    setup.hdr_format = recording.format.hdr_format;
    setup.max_image_size = context->properties.limits.maxImageDimension2D;
    setup.msaa_samples = caps.nearest_samples(plan.msaa_samples);
    setup.tiled_lighting = caps.tiled_lighting;
    setup.ui = request.draw_ui && ui;
    if (swapchain_image) setup.swapchain = {swapchain->image(*swapchain_image), swapchain->extent()};
    if (swapchain_image && recording.view_rect) setup.view_rect = recording.view_rect;
    setup.probe_face = capturing_face;
    setup.environment_maps = environment_array.image.view();
    FrameBuilder builder(setup, history, frame_graph, plan, request);
    declare_frame(builder);
    declared = builder.declared();
    frame_graph.compile();
    frame_graph.realize(*context, frame.retired);
    frame.descriptors.reset(); // the slot's fence has passed: its last frame's sets are free
    frame_graph.bind(context->device, *layouts, frame.descriptors, binding_defaults());
    write_scene_set(frame);

    VkCommandBuffer cmd = frame.cmd;
    VK_CHECK(vkResetCommandPool(context->device, frame.pool, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    frame.pass_names.clear();
    if (frame.timestamps) {
        vkCmdResetQueryPool(cmd, frame.timestamps, 0, 2 + 2 * kMaxTimedPasses);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, frame.timestamps, 0);
    }
    DrawRecorder recorder(*this, cmd, recording, plan);
    builder.set_recording(this, &recording, &recorder);
    PassTimer timer(*context, frame);
    frame_graph.execute(cmd, timer);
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
        VK_CHECK_FAULTABLE(FaultPoint::FenceWait,
                           vkWaitForFences(device, 1, frame.fence.address(), VK_TRUE, UINT64_MAX));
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
        const VkResult acquired = fault_or(FaultPoint::Acquire, [&] {
            return vkAcquireNextImageKHR(device, swapchain->handle(), UINT64_MAX, frame.image_acquired, VK_NULL_HANDLE,
                                         &index);
        });
        if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
            swapchain->recreate({size.width, size.height});
            return {}; // the semaphore was not signalled; try again next frame
        }
        if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);
        image_index = index;
        extent = swapchain->extent();
    }
    // The scene at the view rectangle's size, inside the window (clamped to it).
    std::optional<VkRect2D> view_rect;
    if (swapchain && request.view_rect) {
        const FrameRequest::ViewRect& asked = *request.view_rect;
        const std::uint32_t x = std::min(asked.x, extent.width - 1), y = std::min(asked.y, extent.height - 1);
        const VkExtent2D size{std::max(1u, std::min(asked.width, extent.width - x)),
                              std::max(1u, std::min(asked.height, extent.height - y))};
        view_rect = VkRect2D{{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)}, size};
        extent = size;
    }

    const bool deferred = plan.path == render::RenderingPath::Deferred;
    if (deferred && !caps.deferred_unsupported.empty()) {
        throw Error("backend: a deferred frame plan on a device that cannot run it: " + caps.deferred_unsupported);
    }
    update_sky_map(plan.constants); // before the frame's descriptors name it
    // A shown map's cube exists, black until its probe is prefiltered (show_cube.frag reads its slot).
    const render::ShownMap& shown = plan.shown_map;
    if (shown.kind == render::ShownMap::Kind::EnvironmentMap && shown.index < render::kEnvironmentMaps) {
        ensure_environment_array(environment_array.resolution, shown.index + 1);
    }
    upload_plan_data(frame, plan);
    ++history.frames_declared;
    FrameRecording recording{frame, pipeline_format(plan), extent, view_rect, {}};
    record(recording, graph, plan, request, image_index);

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
    VK_CHECK_FAULTABLE(FaultPoint::Submit, vkQueueSubmit2(context->queue, 1, &submit, frame.fence));
    frame.in_flight = true;
    FrameResult result;
    result.rendered = true;
    result.triangles = recording.counters.triangles;
    result.vertices = recording.counters.vertices;
    result.pipeline_binds = recording.counters.pipeline_binds;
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
        const VkResult presented =
            fault_or(FaultPoint::Present, [&] { return vkQueuePresentKHR(context->queue, &present); });
        if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
            const platform::Extent size = options.window->framebuffer_size();
            if (size.width && size.height) swapchain->recreate({size.width, size.height});
        } else if (presented != VK_SUCCESS) {
            throw_vulkan_error(presented, "vkQueuePresentKHR", __FILE__, __LINE__);
        }
    }

    if (request.capture) {
        VK_CHECK_FAULTABLE(FaultPoint::FenceWait,
                           vkWaitForFences(device, 1, frame.fence.address(), VK_TRUE, UINT64_MAX));
        frame.in_flight = false;
        read_timestamps(frame);
        // The whole window where the UI belongs in a capture of a view rectangle (frame_output.cpp).
        const VkExtent2D shown =
            view_rect && request.draw_ui && ui && request.ui_in_capture ? swapchain->extent() : extent;
        captured.width = shown.width;
        captured.height = shown.height;
        const std::size_t bytes = std::size_t(shown.width) * shown.height * 4;
        const auto* source = static_cast<const std::uint8_t*>(frame.readback.mapped());
        captured.pixels.assign(source, source + bytes);
    }
    const VkExtent2D depth_capture_extent = declared.depth_capture_extent;
    if (request.capture_depth_view && depth_capture_extent.width != 0) {
        VK_CHECK_FAULTABLE(FaultPoint::FenceWait,
                           vkWaitForFences(device, 1, frame.fence.address(), VK_TRUE, UINT64_MAX));
        frame.in_flight = false;
        read_timestamps(frame);
        const std::size_t texels = std::size_t(depth_capture_extent.width) * depth_capture_extent.height;
        captured_depth.width = depth_capture_extent.width;
        captured_depth.height = depth_capture_extent.height;
        captured_depth.depth.resize(texels);
        if (declared.depth_capture_format == VK_FORMAT_D32_SFLOAT) {
            std::memcpy(captured_depth.depth.data(), frame.depth_readback.mapped(), texels * sizeof(float));
        } else {
            const auto* unorm = static_cast<const std::uint16_t*>(frame.depth_readback.mapped());
            for (std::size_t i = 0; i < texels; ++i) captured_depth.depth[i] = float(unorm[i]) / 65535.0f;
        }
    }
    frame_index = (frame_index + 1) % kFramesInFlight;
    result.gpu_ms = last_gpu_ms;
    result.gpu_pass_ms = last_pass_ms;
    result.drawn_depth_views = declared.drawn_depth_views;
    return result;
}

} // namespace engine::vulkan
