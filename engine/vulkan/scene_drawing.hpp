#pragma once
// Internal to engine/vulkan: drawing the plan's scene passes with the pipelines several features
// share. None writes a barrier or begins a rendering instance: the graph does both from the
// pass's declaration.
//   depth_drawing.cpp     depth-only draws of shadow casters (depth views, the camera's depth)
//   forward_drawing.cpp   forward base / add / opaque / transparent draws and the sky (both paths)
#include "engine/vulkan/frame_features.hpp"

namespace engine::vulkan {

// depth_drawing.cpp: a pass's casters, depth only (cutout materials alpha-tested).
void record_depth_draws(PassRecording& rec, const render::PassPlan& pass, DepthTarget target);

// forward_drawing.cpp: one scene pass drawn with the forward pipelines (forward base/add/opaque,
// transparent, sky) into the scene colour; `samples` is the attachments' sample count.
void record_forward_draws(PassRecording& rec, const render::PassPlan& pass,
                          VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

// A full-screen pass into the output from the pass's own set 0 (the HDR resolve, FXAA, shown maps).
void record_output_pass(PassRecording& rec, VkPipeline pipeline);

} // namespace engine::vulkan
