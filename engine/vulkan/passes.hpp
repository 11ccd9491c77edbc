#pragma once
// Internal to engine/vulkan: a frame as render graph passes, and the recorders that draw them, one
// file a pass family. Each recorder is a free function of what it reads (PassInputs); none writes a
// barrier or begins a rendering instance: the graph does both from the pass's declaration.
//   frame_graph.cpp      the frame's declaration: its images and its passes, per path, then UI,
//                        capture and present
//   gbuffer_pass.cpp     the G-buffer
//   reflection_pass.cpp  the deferred reflections: the sky's map and the probe boxes, then into RT3
//   light_passes.cpp     light volumes: stencil marks and lights
//   depth_passes.cpp     depth views (shadow casters into their depth map's layer)
//   forward_passes.cpp   forward base / add / opaque / transparent draws and the sky (both paths), MSAA
//   post_passes.cpp      LDR final decode, debug views, the HDR resolve and FXAA
//   probe_maps.cpp       the environment maps: the sky's, probe captures and their prefilter
#include "engine/vulkan/backend_impl.hpp"
#include "engine/vulkan/render_graph.hpp"

namespace engine::vulkan {

// What every recorder reads: the backend (pipelines, counters), the frame slot (descriptor sets),
// the plan, and the recorder that binds and draws.
struct PassInputs {
    Backend::Impl& backend;
    const FrameSlot& frame;
    const render::FramePlan& plan;
    DrawRecorder& recorder;
};

// gbuffer_pass.cpp: every G-buffer draw, opaque and cutout objects writing their surfaces.
void record_gbuffer(PassInputs& in);

// reflection_pass.cpp: the deferred reflections. Whether the plan draws them; the sky's map and
// the probes' boxes into the reflection buffer; the buffer added to RT3 (the lighting's first draw).
bool reflections_drawn(const render::FramePlan& plan);
void record_reflections(PassInputs& in);
void record_reflections_to_light(PassInputs& in);

// light_passes.cpp: the plan's light stencil and light passes, in order, into RT3 (or the overdraw
// count). `extent` is the rendering area (the stencil clears between batches cover it).
void record_light_volumes(PassInputs& in, VkExtent2D extent);
// The tiled lighting's one dispatch (PassId::LightTiles): a workgroup per kLightTileSize tile of
// `extent`, into RT3 (or the overdraw count), through FrameSlot::tiled_inputs.
void record_light_tiles(PassInputs& in, VkCommandBuffer cmd, VkExtent2D extent);

// forward_passes.cpp: one scene pass drawn with the forward pipelines (forward base/add/opaque,
// transparent, sky) into the scene colour; `samples` is the attachments' sample count.
void record_forward_pass(PassInputs& in, const render::PassPlan& pass,
                         VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

// depth_passes.cpp: a depth view's shadow casters, depth only (cutout materials alpha-tested);
// the camera's depth pass (PassId::Depth) for the screen-space shadows.
void record_depth_view(PassInputs& in, std::uint32_t view);
void record_depth_pass(PassInputs& in, const render::PassPlan& pass);

// post_passes.cpp
void record_final(PassInputs& in);      // LDR: decode RT3 into the output where geometry is
void record_debug_view(PassInputs& in); // a G-buffer target made visible
// A full-screen pass from `set` (post layout) into the output: the HDR resolve, or FXAA.
void record_output_pass(Backend::Impl& backend, VkCommandBuffer cmd, VkPipeline pipeline, VkDescriptorSet set);

// frame_graph.cpp: declares the frame's images and passes into `graph` (after begin_frame). The
// passes' callbacks read `in`, whose recorder must exist by the time the graph executes.
// Returns the frame's images.
FrameTargets declare_frame(Backend::Impl& backend, RenderGraph& graph, const render::FramePlan& plan,
                           const FrameRequest& request, std::optional<std::uint32_t> swapchain_image, PassInputs*& in);

} // namespace engine::vulkan
