#pragma once
// validate_plan: every index a backend follows through a FramePlan, checked once on the CPU before
// anything is uploaded or recorded. The shaders index objects, materials, lights, shadows, probes
// and environment maps with the plan's numbers and the backend binds meshes and image layers by
// them, so one bad index would be a read past a buffer on the GPU (or a crash on lavapipe); here
// it is an engine::Error naming the field, where it is (view, pass, draw, instance), the value and
// the bound. A plan the planner makes always passes (tests/render/validate_plan_test.cpp, the
// scene fuzz target); hand-made plans (backend tests, tools) are held to the same rules.
//
// The plan's CPU-side fields are checked against the GPU data they stand beside: light_info
// against the lights (kind, shadow filter), volume_lights and DrawCommand::probe against the
// instances' ObjectGpu::material, which the shaders read.
#include <cstdint>

#include "engine/render/frame_plan.hpp"
#include "engine/render/probe_capture.hpp"

namespace engine::render {

// What the plan's indices are checked against besides its own arrays: what the backend holds.
struct PlanLimits {
    std::uint32_t meshes = 0;             // library meshes uploaded: a draw's MeshId below this (or a built-in)
    std::uint32_t max_image_size = 4096;  // a depth map's side at most (maxImageDimension2D; 4096 is Vulkan's least)
    std::uint32_t max_image_layers = 256; // a depth map's layers at most (maxImageArrayLayers; 256 is Vulkan's least)
    std::uint32_t environment_maps = kEnvironmentMaps; // environment map slots (probes' maps, the shown map)
};

// Throws engine::Error ("frame plan: ...") at the first index that does not hold:
//  - views: 1 to kMaxViews, views[0] the camera; each pass's view exists and a depth view's passes
//    are Shadows passes; a depth view's map is 1..max_image_size texels a side, its layer below
//    max_image_layers, views of one map have one size; a shadow view's light exists;
//  - every instance names an object; every draw's mesh is a library mesh below limits.meshes or a
//    built-in one; draws of the geometry passes (G-buffer, depth, shadows, forward, transparent)
//    name a material, and each of their instances' objects a material and probes that exist;
//    draws that read objects (all but full-screen ones, light passes included) stay within the
//    instances; a draw's light exists; a dynamic batch's indices and the vertices they reach are
//    within batched_indices/vertices; a screen-space shadow draw names a shadowed light, in a plan
//    with screen_space_shadows;
//  - light volume and tiled-lighting draws: their range of volume_lights exists, each names a
//    light, and the instance's ObjectGpu::material names the same; a shadowed batch is one
//    instance of its shadowed draw.light; a probe box names a probe (DrawCommand::probe) that its
//    instances' materials name too;
//  - lights: light_info has one entry each, of the kind LightGpu::color_type.w says, its
//    shadow_kernel 0 unshadowed, else 1, 3 or 5 as ShadowGpu::filter.y; LightGpu::shadow below
//    shadows.size(); screen_layer below kMaxScreenShadowLayers, for directional lights only, and
//    none without screen_space_shadows; FrameConstants::main_light_shadow's layer and shadow
//    likewise, and main_light_shadow_kernel its shadow's ShadowGpu::filter.y (0 unshadowed);
//  - probes' environment map slots below limits.environment_maps; shown_map names a depth view,
//    an existing screen-space shadow layer or an environment map slot (and a mip up to
//    kProbeMipSteps); brdf is 1, 2 or 3.
void validate_plan(const FramePlan& plan, const PlanLimits& limits);

} // namespace engine::render
