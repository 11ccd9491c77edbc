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
// The sky's draws, the prefilter and read-backs are each a small render graph (environment_graph)
// whose passes declare the mips and layers they touch: the graph derives their barriers, as a
// frame's, and binds the prefilter's source. Both cubes are imported at rest (kEnvironmentRest)
// and left so. All of them are submitted on the frames' queue and waited for; no barrier is
// written here but the one-time transitions of a new cube.
#include <algorithm>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "engine/render/probe_capture.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {
namespace {

constexpr std::uint32_t kSkyMapResolution = 128;
// The prefilter's source cube (prefilter.frag's set 0, binding 0), as its passes' binding declares it.
constexpr SetBinding kSourceBinding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT};

std::uint32_t full_mip_count(std::uint32_t resolution) {
    std::uint32_t levels = 1;
    while ((resolution >> levels) >= 1) ++levels;
    return levels;
}

// The environment graphs' passes get a debug-utils label each; they are no frame's, so no timings.
class PassLabels final : public PassObserver {
public:
    explicit PassLabels(const Context& context) : context_(context) {}
    void begin(VkCommandBuffer cmd, const std::string& name) override { context_.begin_label(cmd, name.c_str()); }
    void end(VkCommandBuffer cmd) override { context_.end_label(cmd); }

private:
    const Context& context_;
};

// A face drawn whole: one mip of one layer, what was there dropped.
Access face_target(ResourceId cube, std::uint32_t mip, std::uint32_t layer) {
    return color(cube, VK_ATTACHMENT_LOAD_OP_DONT_CARE).mips(mip).layers(layer);
}

// One full-screen triangle into the pass's face (the graph began the rendering instance and set
// the viewport), with the environment layout: the pass's set 0 where it binds one (the prefilter's source).
void draw_face(const Backend::Impl& backend, const PassContext& pass, VkPipeline pipeline,
               const EnvironmentPushConstants& constants) {
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    if (pass.sets[0] != VK_NULL_HANDLE) {
        vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backend.environment_layout, 0, 1,
                                &pass.sets[0], 0, nullptr);
    }
    vkCmdPushConstants(pass.cmd, backend.environment_layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(constants),
                       &constants);
    vkCmdDraw(pass.cmd, 3, 1, 0, 0);
}

// One mip of a cube's six faces (of an array's cube from `first_layer`).
struct CubeMip {
    VkImage image = VK_NULL_HANDLE;
    std::uint32_t mip = 0;
    std::uint32_t first_layer = 0;
    std::int32_t base_size = 0; // mip 0's: a mip's is halved per level, at least 1
    VkOffset3D extent() const {
        const std::int32_t size = std::max(base_size >> mip, 1);
        return {size, size, 1};
    }
};
// Blits the faces whole, filtered (the mip chain's downsampling, the mirror's scaling).
void blit_faces(VkCommandBuffer cmd, const CubeMip& src, const CubeMip& dst) {
    VkImageBlit blit{};
    blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, src.mip, src.first_layer, render::kCubeFaces};
    blit.srcOffsets[1] = src.extent();
    blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, dst.mip, dst.first_layer, render::kCubeFaces};
    blit.dstOffsets[1] = dst.extent();
    vkCmdBlitImage(cmd, src.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
}

void check_slot(std::uint32_t slot) {
    if (slot >= render::kEnvironmentMaps) {
        throw Error("backend: environment map slot " + std::to_string(slot) + " (0 to " +
                    std::to_string(render::kEnvironmentMaps - 1) + ")");
    }
}

} // namespace

void Backend::Impl::create_environment_resources() {
    // The set layout is the one the prefilter passes' binding derives (the same handle), so the
    // sets the graph writes fit the pipelines' layout.
    const VkDescriptorSetLayout source = layouts->set_layout({&kSourceBinding, 1});
    environment_layout =
        layouts->pipeline_layout({&source, 1}, {VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(EnvironmentPushConstants)});
    environment_descriptors = DescriptorAllocator(context->device);
    // The array exists from the start: the frames bind it before any map is made.
    ensure_environment_array(kSkyMapResolution, 1);
}

void Backend::Impl::run_environment_graph(const char* label) {
    RenderGraph& graph = environment_graph;
    graph.compile();
    RetireQueue retired; // the graph makes no image (all are imported): nothing to retire
    graph.realize(*context, retired);
    environment_descriptors.reset(); // the last environment graph was waited for
    graph.bind(context->device, *layouts, environment_descriptors, binding_defaults());
    PassLabels labels(*context);
    context->submit_and_wait([&](VkCommandBuffer cmd) {
        context->begin_label(cmd, label);
        graph.execute(cmd, labels);
        context->end_label(cmd);
    });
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
        transition_image(cmd, map.captured.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         kEnvironmentRest.layout, VK_PIPELINE_STAGE_2_NONE, 0, kEnvironmentRest.stages,
                         kEnvironmentRest.access);
    });
    map.resolution = resolution;
    return map;
}

void Backend::Impl::ensure_environment_array(std::uint32_t resolution, std::uint32_t cubes) {
    if (environment_array.resolution >= resolution && environment_array.cubes >= cubes) return;
    VK_CHECK(vkDeviceWaitIdle(context->device)); // frames in flight may sample the old array
    EnvironmentArray grown;
    grown.resolution = std::max(resolution, environment_array.resolution);
    grown.cubes = std::max(cubes, environment_array.cubes);
    const std::uint32_t mips = render::probe_mip_levels(grown.resolution);
    const std::uint32_t layers = grown.cubes * render::kCubeFaces;
    grown.image = Image(*context, {.format = kEnvironmentFormat,
                                   .extent = {grown.resolution, grown.resolution},
                                   .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                            VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                   .mip_levels = mips,
                                   .layers = layers,
                                   .cube = true,
                                   .array = true});
    // Black until a map is prefiltered into a cube.
    context->submit_and_wait([&](VkCommandBuffer cmd) {
        const VkImage image = grown.image.handle();
        transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, mips, 0, layers};
        vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
        transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         kEnvironmentRest.layout, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         kEnvironmentRest.stages, kEnvironmentRest.access);
    });
    const bool same_faces = environment_array.resolution == grown.resolution;
    if (same_faces) copy_environment_cubes(environment_array, grown);
    environment_array = std::move(grown);
    if (same_faces) return;
    for (std::uint32_t slot = 0; slot < render::kEnvironmentMaps; ++slot) {
        if (environment_maps[slot].ready) prefilter_environment_map(slot);
    }
}

void Backend::Impl::copy_environment_cubes(const EnvironmentArray& from, const EnvironmentArray& to) {
    const std::uint32_t mips = from.image.desc().mip_levels;
    const std::uint32_t layers = from.cubes * render::kCubeFaces;
    RenderGraph& graph = environment_graph;
    graph.begin_frame({from.resolution, from.resolution});
    const ResourceId source =
        graph.import("environment maps (before growing)", from.image, kEnvironmentRest, kEnvironmentRest);
    const ResourceId target = graph.import("environment maps", to.image, kEnvironmentRest, kEnvironmentRest);
    const VkImage source_image = from.image.handle();
    const VkImage target_image = to.image.handle();
    const std::uint32_t size = from.resolution;
    graph.add_pass({.name = "copy environment maps",
                    .accesses = {transfer_src(source).mips(0, mips).layers(0, layers),
                                 transfer_dst(target).mips(0, mips).layers(0, layers)},
                    .renders = false},
                   [=](PassContext& pass) {
                       std::vector<VkImageCopy> regions(mips);
                       for (std::uint32_t mip = 0; mip < mips; ++mip) {
                           const std::uint32_t extent = std::max(size >> mip, 1u);
                           regions[mip].srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, layers};
                           regions[mip].dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, layers};
                           regions[mip].extent = {extent, extent, 1};
                       }
                       vkCmdCopyImage(pass.cmd, source_image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target_image,
                                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, mips, regions.data());
                   });
    run_environment_graph("copy environment maps");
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
    std::memcpy(push.zenith, &colors[0], sizeof(push.zenith)); // rgb
    std::memcpy(push.horizon, &colors[1], sizeof(push.horizon));
    std::memcpy(push.ground, &colors[2], sizeof(push.ground));
    RenderGraph& graph = environment_graph;
    graph.begin_frame({map.resolution, map.resolution});
    const ResourceId cube = graph.import("sky captured cube", map.captured, kEnvironmentRest, kEnvironmentRest);
    for (std::uint32_t face = 0; face < render::kCubeFaces; ++face) {
        push.face = face;
        graph.add_pass({"sky face " + std::to_string(face), {face_target(cube, 0, face)}},
                       [this, sky_cube, push](PassContext& pass) { draw_face(*this, pass, sky_cube, push); });
    }
    run_environment_graph("sky environment map");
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
    const Image& cube = environment_map(slot, resolution).captured;
    update_sky_map(plan.constants); // what the capture's surfaces reflect
    FrameSlot& frame = capture_slot;
    capturing_face = FrameSetup::ProbeFace{slot, face, cube.handle(), resolution, cube.desc().mip_levels};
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
    // Before this map's graph is declared: a larger array prefilters every ready map into it again
    // (each a graph of its own, run to the end).
    ensure_environment_array(map.resolution, slot + 1);
    const std::uint32_t source_mips = map.captured.desc().mip_levels;
    const std::uint32_t mips = environment_array.image.desc().mip_levels;
    const std::uint32_t first_layer = slot * render::kCubeFaces;
    const auto size = static_cast<std::int32_t>(map.resolution);
    const auto target_size = static_cast<std::int32_t>(environment_array.resolution);
    const VkImage captured = map.captured.handle();
    const VkImage filtered = environment_array.image.handle();

    RenderGraph& graph = environment_graph;
    graph.begin_frame({environment_array.resolution, environment_array.resolution});
    const ResourceId source = graph.import("environment map " + std::to_string(slot) + " captured cube", map.captured,
                                           kEnvironmentRest, kEnvironmentRest);
    const ResourceId array =
        graph.import("environment maps", environment_array.image, kEnvironmentRest, kEnvironmentRest);
    // The source's mip chain, each level blitted from the one above: the filtered samples read it.
    for (std::uint32_t level = 1; level < source_mips; ++level) {
        graph.add_pass({.name = "source mip " + std::to_string(level),
                        .accesses = {transfer_src(source).mips(level - 1), transfer_dst(source).mips(level)},
                        .renders = false},
                       [=](PassContext& pass) {
                           blit_faces(pass.cmd, {captured, level - 1, 0, size}, {captured, level, 0, size});
                       });
    }
    // Mip 0 is the mirror: the captured faces as they are (scaled to the array's size).
    graph.add_pass({.name = "mirror",
                    .accesses = {transfer_src(source).mips(0),
                                 transfer_dst(array).mips(0).layers(first_layer, render::kCubeFaces)},
                    .renders = false},
                   [=](PassContext& pass) {
                       blit_faces(pass.cmd, {captured, 0, 0, size}, {filtered, 0, first_layer, target_size});
                   });
    // The other mips: GGX of the source for the mip's roughness, a face a pass.
    EnvironmentPushConstants push{};
    push.source_size = float(map.resolution);
    for (std::uint32_t mip = 1; mip < mips; ++mip) {
        push.roughness = render::roughness_for_probe_mip(float(mip));
        for (std::uint32_t face = 0; face < render::kCubeFaces; ++face) {
            push.face = face;
            graph.add_pass({"prefilter mip " + std::to_string(mip) + " face " + std::to_string(face),
                            {face_target(array, mip, first_layer + face),
                             sampled(source).at(0, kSourceBinding.binding, Filter::Trilinear)}},
                           [this, prefilter, push](PassContext& pass) { draw_face(*this, pass, prefilter, push); });
        }
    }
    run_environment_graph("prefilter environment map");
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
    RenderGraph& graph = environment_graph;
    graph.begin_frame({size, size});
    const ResourceId array =
        graph.import("environment maps", environment_array.image, kEnvironmentRest, kEnvironmentRest);
    const VkImage filtered = environment_array.image.handle();
    const VkBuffer target = readback.handle();
    graph.add_pass({.name = "read environment map",
                    .accesses = {transfer_src(array).mips(mip).layers(first_layer, render::kCubeFaces)},
                    .renders = false,
                    .host_reads = true},
                   [=](PassContext& pass) {
                       VkBufferImageCopy region{};
                       region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, first_layer, render::kCubeFaces};
                       region.imageExtent = {size, size, 1};
                       vkCmdCopyImageToBuffer(pass.cmd, filtered, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, 1,
                                              &region);
                   });
    run_environment_graph("read environment map");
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
