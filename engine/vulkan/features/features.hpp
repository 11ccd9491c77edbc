#pragma once
// The built-in features' entry points, one file each (frame_features.hpp says what a feature is;
// frame_features.cpp lists them per path, in pass order).
#include "engine/vulkan/frame_features.hpp"

namespace engine::vulkan {

// Both paths.
void add_shadow_maps(FrameBuilder& frame); // shadow_maps.cpp: the depth views, one pass each
// shadow_maps.cpp: a later directional light's cascades, which share the first one's layers when
// the frame has the screen-space pass, declared just before that pass collects them.
void add_collected_cascades(FrameBuilder& frame, std::uint32_t light);
void add_scene_targets(FrameBuilder& frame);  // scene_targets.cpp: the output, depth and HDR colour
void add_camera_depth(FrameBuilder& frame);   // camera_depth.cpp: the camera's depth for screen-space shadows
void add_screen_shadows(FrameBuilder& frame); // screen_shadows.cpp
void add_post(FrameBuilder& frame);           // post.cpp: the HDR resolve, FXAA
// Forward.
void add_forward_shading(FrameBuilder& frame); // forward_shading.cpp: every forward scene pass, MSAA
// Deferred.
void add_gbuffer(FrameBuilder& frame); // gbuffer.cpp
void add_decals(FrameBuilder& frame);  // decals.cpp: deferred decals (decals.*)
extern const std::array<render::SettingDecl, 1> kDecalSettings;
void add_gbuffer_no_decals(FrameBuilder& frame);    // gbuffer.cpp: the objects that receive no decals, after them
void add_deferred_reflections(FrameBuilder& frame); // deferred_reflections.cpp
void add_tiled_lighting(FrameBuilder& frame);       // tiled_lighting.cpp
void add_deferred_lighting(FrameBuilder& frame);    // deferred_lighting.cpp: light volumes into RT3
void add_debug_view(FrameBuilder& frame);           // debug_view.cpp: a G-buffer target made visible
void add_forward_phases(FrameBuilder& frame);       // forward_phases.cpp: final decode, sky, forward, transparent
// The fused layout's composite (render::DeferredPasses::Fused; deferred_lighting.cpp): what it
// reflects, from what the frame published, and its draw (the draw names its light or none).
CompositeReflections composite_reflections(const FrameBuilder& frame);
// A fused LDR frame with surfaces: the composite's pass draws the final pass's draw and the sky,
// which the forward phases then leave out.
bool composite_pass_runs(const render::FramePlan& plan);
void record_composite(PassRecording& rec, const render::DrawCommand& draw, CompositeReflections reflections);
// Both paths, beyond Unity's built-in path.
void add_ambient_occlusion(FrameBuilder& frame); // ambient_occlusion.cpp: SSAO (ssao.*)
extern const std::array<render::SettingDecl, 5> kAmbientOcclusionSettings;
void add_yardstick(FrameBuilder& frame); // yardstick.cpp: the bench's floor passes (yardstick.pass)
extern const std::array<render::SettingDecl, 1> kYardstickSettings;
// Every frame's end.
void add_shown_map(FrameBuilder& frame);       // shown_map.cpp: the frame debugger's map or cube
void add_probe_face_copy(FrameBuilder& frame); // probe_face.cpp: a capture's colour into its cube face
void add_frame_output(FrameBuilder& frame);    // frame_output.cpp: UI, capture copy, present blit

// The plan's passes must be ones its path runs (an Error naming the pass otherwise).
void check_path_passes(const render::FramePlan& plan);

// The shadow maps and screen-space shadows that `board` holds, sampled at set 2 (shadows.glsl),
// dummies (lit) for those the frame has not: every pass whose shaders shade lights declares them.
void add_shadow_reads(const Blackboard& board, std::vector<Access>& accesses);

} // namespace engine::vulkan
