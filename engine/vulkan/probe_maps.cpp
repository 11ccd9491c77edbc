// Environment maps: the sky's and the reflection probes' cube maps, captured and prefiltered.
//   - The sky's map (slot 0) is drawn from the plan's sky colours (sky_cube.frag), a face a draw,
//     whenever they change.
//   - A probe's face is a frame plan of its own (the planner's PlanRequest::capture: forward, HDR,
//     a face's size) recorded through a render graph of its own in a frame slot of its own, whose
//     last pass blits the HDR colour into the face, mirrored left to right (a cube's faces are
//     seen from inside).
//   - The prefilter makes the captured cube's mip chain (blits), copies mip 0 (the mirror) into
//     the slot's cube of the environment array and convolves every other mip with GGX for its
//     roughness (prefilter.frag). The array's faces are as large as the largest capture.
// Captures and prefilters are submitted on the frames' queue and waited for; their barriers are
// written here (the graph tracks layers, not mips). Both cubes rest in SHADER_READ_ONLY_OPTIMAL.
#include <algorithm>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "engine/geometry/primitives.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {
namespace {

constexpr std::uint32_t kSkyMapResolution = 128;
constexpr std::uint32_t kPrefilterSamples = 32;

// A barrier on some mips of the six faces from `first_layer` on (a cube, or one of the array's).
void mip_barrier(VkCommandBuffer cmd, VkImage image, std::uint32_t first_mip, std::uint32_t mip_count,
                 VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                 VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access, std::uint32_t first_layer = 0) {
    VkImageMemoryBarrier2 barrier =
        image_barrier(image, VK_IMAGE_ASPECT_COLOR_BIT, from, to, src_stage, src_access, dst_stage, dst_access);
    barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, first_mip, mip_count, first_layer, render::kCubeFaces};
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

// Whatever touched the image before (a frame sampling it, a capture's blit, a draw into it).
constexpr VkPipelineStageFlags2 kAnyStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
constexpr VkAccessFlags2 kAnyWrite = VK_ACCESS_2_MEMORY_WRITE_BIT;
constexpr VkImageLayout kRest = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

std::uint32_t full_mip_count(std::uint32_t resolution) {
    std::uint32_t levels = 1;
    while ((resolution >> levels) >= 1) ++levels;
    return levels;
}

// Draws one full-screen triangle into `target` (size x size) with the environment layout.
void draw_face(Backend::Impl& backend, VkCommandBuffer cmd, VkImageView target, std::uint32_t size, VkPipeline pipeline,
               const EnvironmentPushConstants& constants) {
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = target;
    attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {size, size}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &attachment;
    vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0.0f, 0.0f, float(size), float(size), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {size, size}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backend.environment_layout, 0, 1,
                            &backend.environment_source_set, 0, nullptr);
    vkCmdPushConstants(cmd, backend.environment_layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(constants), &constants);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
}

void check_slot(std::uint32_t slot) {
    if (slot >= render::kEnvironmentMaps) {
        throw Error("backend: environment map slot " + std::to_string(slot) + " (0 to " +
                    std::to_string(render::kEnvironmentMaps - 1) + ")");
    }
}

} // namespace

void EnvironmentArray::release(VkDevice device) {
    for (VkImageView view : targets) vkDestroyImageView(device, view, nullptr);
    targets.clear();
    image.reset();
    resolution = 0;
}

void Backend::Impl::create_environment_resources() {
    VkDevice device = context->device;
    probe_box = upload_mesh(geometry::make_cube(1.0f));

    const VkDescriptorSetLayoutBinding source{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                              VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = 1;
    set_info.pBindings = &source;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, environment_set_layout.replace(device)));
    const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(EnvironmentPushConstants)};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = environment_set_layout.address();
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, environment_layout.replace(device)));
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &size;
    VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, environment_pool.replace(device)));
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = environment_pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = environment_set_layout.address();
    VK_CHECK(vkAllocateDescriptorSets(device, &alloc, &environment_source_set));
    // The array exists from the start (the frames bind it before any map is made); until a
    // prefilter names its source, the source set names the array (never an unwritten binding).
    ensure_environment_array(kSkyMapResolution);
    set_prefilter_source(environment_array.image.view());
}

void Backend::Impl::set_prefilter_source(VkImageView view) {
    const VkDescriptorImageInfo source{environment_sampler, view, kRest};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = environment_source_set;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &source;
    vkUpdateDescriptorSets(context->device, 1, &write, 0, nullptr);
}

EnvironmentMap& Backend::Impl::environment_map(std::uint32_t slot, std::uint32_t resolution) {
    check_slot(slot);
    if (!scene::valid_probe_resolution(resolution)) {
        throw Error("backend: environment map resolution " + std::to_string(resolution) +
                    " (a power of two, 16 to 2048)");
    }
    EnvironmentMap& map = environment_maps[slot];
    if (map.resolution == resolution) return map;
    // Frames in flight may sample the old images.
    VK_CHECK(vkDeviceWaitIdle(context->device));
    map = EnvironmentMap{};
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    map.captured = Image(*context, {.format = kEnvironmentFormat,
                                    .extent = {resolution, resolution},
                                    .usage = usage,
                                    .mip_levels = full_mip_count(resolution),
                                    .layers = render::kCubeFaces,
                                    .cube = true});
    context->submit_and_wait([&](VkCommandBuffer cmd) {
        transition_image(cmd, map.captured.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, kRest,
                         VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    map.resolution = resolution;
    return map;
}

void Backend::Impl::ensure_environment_array(std::uint32_t resolution) {
    if (environment_array.resolution >= resolution) return;
    VK_CHECK(vkDeviceWaitIdle(context->device)); // frames in flight may sample the old array
    environment_array.release(context->device);
    const std::uint32_t mips = render::probe_mip_levels(resolution);
    const std::uint32_t layers = render::kEnvironmentMaps * render::kCubeFaces;
    environment_array.image =
        Image(*context, {.format = kEnvironmentFormat,
                         .extent = {resolution, resolution},
                         .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                  VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                         .mip_levels = mips,
                         .layers = layers,
                         .cube = true});
    VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view_info.image = environment_array.image.handle();
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = kEnvironmentFormat;
    for (std::uint32_t mip = 0; mip < mips; ++mip) {
        for (std::uint32_t layer = 0; layer < layers; ++layer) {
            view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 1, layer, 1};
            VkImageView view = VK_NULL_HANDLE;
            VK_CHECK(vkCreateImageView(context->device, &view_info, nullptr, &view));
            environment_array.targets.push_back(view);
        }
    }
    // Black until a map is prefiltered into a cube.
    context->submit_and_wait([&](VkCommandBuffer cmd) {
        const VkImage image = environment_array.image.handle();
        transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, mips, 0, layers};
        vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
        transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kRest,
                         VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    environment_array.resolution = resolution;
    for (std::uint32_t slot = 0; slot < render::kEnvironmentMaps; ++slot) {
        if (environment_maps[slot].ready) prefilter_environment_map(slot);
    }
}

std::uint32_t Backend::Impl::shown_environment_slot(std::uint32_t slot) const {
    return slot < render::kEnvironmentMaps && environment_maps[slot].ready ? slot : render::kSkyMap;
}

void Backend::Impl::update_sky_map(const render::FrameConstants& constants) {
    const glm::vec4 colors[3] = {constants.sky_zenith, constants.sky_horizon, constants.ground};
    EnvironmentMap& map = environment_map(render::kSkyMap, kSkyMapResolution);
    if (map.ready && std::equal(colors, colors + 3, sky_map_colors)) return;
    const VkPipeline sky_cube = pipelines.environment({EnvironmentShader::SkyCube, environment_layout});
    EnvironmentPushConstants push{};
    std::memcpy(push.zenith, &colors[0], sizeof(push.zenith));
    std::memcpy(push.horizon, &colors[1], sizeof(push.horizon));
    std::memcpy(push.ground, &colors[2], sizeof(push.ground));
    context->submit_and_wait([&](VkCommandBuffer cmd) {
        context->begin_label(cmd, "sky environment map");
        mip_barrier(cmd, map.captured.handle(), 0, 1, kRest, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kAnyStage, 0,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        for (std::uint32_t face = 0; face < render::kCubeFaces; ++face) {
            push.face = face;
            draw_face(*this, cmd, map.captured.layer_view(face), map.resolution, sky_cube, push);
        }
        mip_barrier(cmd, map.captured.handle(), 0, 1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kRest,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        context->end_label(cmd);
    });
    std::copy(colors, colors + 3, sky_map_colors);
    prefilter_environment_map(render::kSkyMap);
}

void Backend::Impl::capture_probe_face(const render::FramePlan& plan, std::uint32_t slot, std::uint32_t face,
                                       std::uint32_t resolution) {
    if (slot == render::kSkyMap) throw Error("backend: slot 0 holds the sky's map; probes start at 1");
    if (face >= render::kCubeFaces) throw Error("backend: cube face " + std::to_string(face) + " (0 to 5)");
    if (plan.path != render::RenderingPath::Forward || !plan.hdr) {
        throw Error("backend: a probe capture plan must be forward and HDR (render::capture_view_settings)");
    }
    environment_map(slot, resolution);
    update_sky_map(plan.constants); // what the capture's surfaces reflect
    FrameSlot& frame = capture_slot;
    capturing_face = FrameSetup::ProbeFace{slot, face, environment_maps.at(slot).captured.handle(), resolution};
    try {
        upload_plan_data(frame, plan);
        FrameRecording recording{frame, pipeline_format(plan), {resolution, resolution}};
        record(recording, capture_graph, plan, {}, std::nullopt);
    } catch (...) {
        capturing_face.reset();
        throw;
    }
    capturing_face.reset();
    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = frame.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    VK_CHECK(vkResetFences(context->device, 1, frame.fence.address()));
    VK_CHECK_FAULTABLE(FaultPoint::Submit, vkQueueSubmit2(context->queue, 1, &submit, frame.fence));
    VK_CHECK_FAULTABLE(FaultPoint::FenceWait,
                       vkWaitForFences(context->device, 1, frame.fence.address(), VK_TRUE, UINT64_MAX));
    frame.timestamps_written = false; // the frames' timings are the frames' own
    frame.retired.release_all();
}

void Backend::Impl::prefilter_environment_map(std::uint32_t slot) {
    check_slot(slot);
    EnvironmentMap& map = environment_maps[slot];
    if (map.resolution == 0)
        throw Error("backend: environment map slot " + std::to_string(slot) + " was never captured");
    const VkPipeline prefilter = pipelines.environment({EnvironmentShader::Prefilter, environment_layout});
    set_prefilter_source(map.captured.view());

    ensure_environment_array(map.resolution);
    const std::uint32_t source_mips = map.captured.desc().mip_levels;
    const std::uint32_t mips = environment_array.image.desc().mip_levels;
    const std::uint32_t target_size = environment_array.resolution;
    const std::uint32_t first_layer = slot * render::kCubeFaces;
    const auto size = static_cast<std::int32_t>(map.resolution);
    context->submit_and_wait([&](VkCommandBuffer cmd) {
        context->begin_label(cmd, "prefilter environment map");
        // The source's mip chain, each level blitted from the one above: the filtered samples read it.
        const VkImage captured = map.captured.handle();
        for (std::uint32_t level = 1; level < source_mips; ++level) {
            // Level 0 rests; the levels below it arrive from the blit that just wrote them.
            mip_barrier(cmd, captured, level - 1, 1, level == 1 ? kRest : VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kAnyStage, kAnyWrite, VK_PIPELINE_STAGE_2_BLIT_BIT,
                        VK_ACCESS_2_TRANSFER_READ_BIT);
            mip_barrier(cmd, captured, level, 1, kRest, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kAnyStage, 0,
                        VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
            VkImageBlit blit{};
            blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, render::kCubeFaces};
            blit.srcOffsets[1] = {std::max(size >> (level - 1), 1), std::max(size >> (level - 1), 1), 1};
            blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, render::kCubeFaces};
            blit.dstOffsets[1] = {std::max(size >> level, 1), std::max(size >> level, 1), 1};
            vkCmdBlitImage(cmd, captured, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, captured,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
            mip_barrier(cmd, captured, level - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kRest,
                        VK_PIPELINE_STAGE_2_BLIT_BIT, 0, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        }
        mip_barrier(cmd, captured, source_mips - 1, 1, source_mips > 1 ? VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL : kRest,
                    kRest, kAnyStage, kAnyWrite, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);

        // Mip 0 is the mirror: the captured faces as they are (scaled to the array's size).
        const VkImage filtered = environment_array.image.handle();
        mip_barrier(cmd, captured, 0, 1, kRest, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kAnyStage, kAnyWrite,
                    VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        mip_barrier(cmd, filtered, 0, 1, kRest, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kAnyStage, 0,
                    VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, first_layer);
        VkImageBlit copy{};
        copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, render::kCubeFaces};
        copy.srcOffsets[1] = {size, size, 1};
        copy.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, first_layer, render::kCubeFaces};
        copy.dstOffsets[1] = {static_cast<std::int32_t>(target_size), static_cast<std::int32_t>(target_size), 1};
        vkCmdBlitImage(cmd, captured, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, filtered,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy, VK_FILTER_LINEAR);
        mip_barrier(cmd, captured, 0, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kRest, VK_PIPELINE_STAGE_2_BLIT_BIT, 0,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        mip_barrier(cmd, filtered, 0, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kRest, VK_PIPELINE_STAGE_2_BLIT_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, first_layer);

        // The other mips: GGX of the source for the mip's roughness.
        if (mips > 1) {
            mip_barrier(cmd, filtered, 1, mips - 1, kRest, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kAnyStage, 0,
                        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                        first_layer);
            EnvironmentPushConstants push{};
            push.source_size = float(map.resolution);
            push.samples = kPrefilterSamples;
            const std::uint32_t layers = render::kEnvironmentMaps * render::kCubeFaces;
            for (std::uint32_t mip = 1; mip < mips; ++mip) {
                push.roughness = render::roughness_for_probe_mip(float(mip));
                for (std::uint32_t face = 0; face < render::kCubeFaces; ++face) {
                    push.face = face;
                    draw_face(*this, cmd, environment_array.targets[mip * layers + first_layer + face],
                              std::max(target_size >> mip, 1u), prefilter, push);
                }
            }
            mip_barrier(cmd, filtered, 1, mips - 1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kRest,
                        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, first_layer);
        }
        context->end_label(cmd);
    });
    map.ready = true;
}

CubeMapImage Backend::Impl::read_environment_map(std::uint32_t slot, std::uint32_t mip) {
    check_slot(slot);
    EnvironmentMap& map = environment_maps[slot];
    if (!map.ready) throw Error("backend: environment map slot " + std::to_string(slot) + " holds no map yet");
    const std::uint32_t mips = environment_array.image.desc().mip_levels;
    if (mip >= mips) {
        throw Error("backend: environment maps have " + std::to_string(mips) + " mips, not " + std::to_string(mip + 1));
    }
    const std::uint32_t size = std::max(environment_array.resolution >> mip, 1u);
    const std::uint32_t first_layer = slot * render::kCubeFaces;
    const VkDeviceSize face_bytes = VkDeviceSize(size) * size * 8; // RGBA16F
    Buffer readback(*context, face_bytes * render::kCubeFaces, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    context->submit_and_wait([&](VkCommandBuffer cmd) {
        const VkImage filtered = environment_array.image.handle();
        mip_barrier(cmd, filtered, mip, 1, kRest, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kAnyStage, kAnyWrite,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, first_layer);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, first_layer, render::kCubeFaces};
        region.imageExtent = {size, size, 1};
        vkCmdCopyImageToBuffer(cmd, filtered, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1, &region);
        mip_barrier(cmd, filtered, mip, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kRest, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, first_layer);
        host_read_barrier(cmd);
    });
    CubeMapImage image;
    image.size = size;
    const auto* halves = static_cast<const std::uint16_t*>(readback.mapped());
    for (std::uint32_t face = 0; face < render::kCubeFaces; ++face) {
        std::vector<float>& out = image.faces[face];
        out.resize(std::size_t(size) * size * 4);
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::unpackHalf1x16(halves[face * out.size() + i]);
    }
    return image;
}

// The public calls.
void Backend::capture_probe_face(const render::FramePlan& face_plan, std::uint32_t slot, std::uint32_t face,
                                 std::uint32_t resolution) {
    impl_->capture_probe_face(face_plan, slot, face, resolution);
}
void Backend::prefilter_probe(std::uint32_t slot) { impl_->prefilter_environment_map(slot); }
bool Backend::environment_map_ready(std::uint32_t slot) const {
    return slot < render::kEnvironmentMaps && impl_->environment_maps[slot].ready;
}
CubeMapImage Backend::read_environment_map(std::uint32_t slot, std::uint32_t mip) {
    return impl_->read_environment_map(slot, mip);
}
std::uint32_t Backend::environment_map_mips(std::uint32_t slot) const {
    return slot < render::kEnvironmentMaps && impl_->environment_maps[slot].ready
               ? impl_->environment_array.image.desc().mip_levels
               : 0;
}

} // namespace engine::vulkan
