#pragma once
// Which visible lights cast shadows this frame, and what their shadows are made of: the depth
// views that draw their maps (a directional light's cascades, a spot light's map, a point light's
// six cube faces) and the ShadowGpu the lighting shaders sample them through (shaders/shadows.glsl).
//
// Plain data in and out, before the renderables are extracted: the views go into the planner's
// fused cull (casters outside the camera's view still cast) like PlanRequest::depth_views.
// Lights are taken main light first, then in visible order, while the frame's views last
// (kMaxViews); a light that does not fit is counted in `dropped`, drawn unshadowed.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/render/depth_view.hpp"
#include "engine/render/quality_tiers.hpp"
#include "engine/render/render_data.hpp"

namespace engine::render {

// The most shadowed directional lights a frame has: each has a layer of the screen-space shadow
// texture where the frame has one (ShadowSettings::screen_space), and 1 to 4 cascades of its views.
inline constexpr std::uint32_t kMaxScreenShadowLayers = 4;

struct ShadowPlan {
    std::vector<DepthViewRequest> views;     // the maps' views, map after map, layer order within one
    std::vector<std::uint32_t> view_light;   // per view: the LightSoa light whose shadow it draws
    std::vector<ShadowGpu> shadows;          // FramePlan::shadows
    std::vector<std::uint32_t> kernel;       // per shadow: its filter's width in texels (1, 3, 5; LightInfo)
    std::vector<std::uint32_t> light_shadow; // per LightSoa light: its index in `shadows`, or kNoShadow
    // Per LightSoa light: a directional light's screen layer, or kNoShadow (every light without the
    // screen-space pass).
    std::vector<std::uint32_t> screen_layer;
    std::array<std::uint32_t, kShadowMapKinds> map_size{}; // per ShadowMapKind (0: no map)
    // Per ShadowMapKind. With the screen-space pass every directional light's cascades are the
    // same layers (drawn and collected one light after another), so the cascade map has as many
    // layers as one light has cascades.
    std::array<std::uint32_t, kShadowMapKinds> map_layers{};
    std::uint32_t screen_layers = 0; // one per shadowed directional light; 0 without the screen-space pass
    std::uint32_t dropped = 0;
    // plan_shadows' scratch (kept, so a steady scene plans without allocating): the shadowed
    // lights of each map kind, in layer order.
    std::array<std::vector<std::uint32_t>, kShadowMapKinds> lights_by_kind;
};

// A light's shadows after the frame's switch and the tier's quality: the switch's On makes every
// light soft, Off none; HardOnly draws soft lights hard; Disable draws none.
scene::ShadowMode effective_shadow_mode(scene::ShadowMode light, const ShadowSettings& settings);

// Fills `out` (keeping its capacity) for the lights `visible` (indices into `lights`, the main
// light among them or kNoLight), seen by `camera`, with at most `view_budget` depth views.
// Directional shadows need a perspective camera (an orthographic one draws them unshadowed).
// Throws engine::Error for settings no map can have (see directional_cascades).
void plan_shadows(const LightSoa& lights, std::span<const std::uint32_t> visible, std::uint32_t main_light,
                  const ViewInfo& camera, const ShadowSettings& settings, std::size_t view_budget, ShadowPlan& out);

// World -> (u, v in 0..1, depth) of a depth view: the texture coordinates of its map.
glm::mat4 world_to_map(const DepthViewRequest& view);

} // namespace engine::render
