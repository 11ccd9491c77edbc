#pragma once
// Quality tiers (Unity's Graphics settings, tiers 1-3) and how a view's settings are resolved from
// the tier, the camera's own overrides and what the device can do. The editor's "graphics
// emulation" is QualitySettings::emulate(tier): it takes effect on the next planned frame.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "engine/render/feature_settings.hpp"
#include "engine/render/frame_plan.hpp"
#include "engine/scene/camera.hpp"

namespace engine::render {

// Unity's quality setting "Shadows": none, hard only (soft lights are drawn hard), or both.
enum class ShadowQuality : std::uint8_t { Disable, HardOnly, HardAndSoft };
// Every light's shadows at once, for the tutorial's comparison (the demo's --shadows and panel):
// as the scene says, soft for every light, or none.
enum class ShadowSwitch : std::uint8_t { Scene, On, Off };
std::string_view shadow_switch_name(ShadowSwitch s);
std::optional<ShadowSwitch> shadow_switch_from_name(std::string_view name); // "scene", "on", "off"

// The shadow settings a view renders with (the tier's, the device's depth clamp, the switch).
struct ShadowSettings {
    ShadowQuality quality = ShadowQuality::HardAndSoft;
    ShadowSwitch lights = ShadowSwitch::Scene;
    float distance = 150.0f; // shadows reach this far from the camera, fading over its last tenth
    int cascades = 4;        // directional lights: 1, 2 or 4 (Unity's split ratios)
    // Square map sizes per light kind (each cascade has a map of the directional size).
    std::uint32_t directional_resolution = 2048;
    std::uint32_t spot_resolution = 1024;
    std::uint32_t point_resolution = 512; // each cube face
    int soft_kernel = 5;                  // soft shadows: a tent filter of 3x3 or 5x5 texels
    float cascade_blend = 0.1f; // the band at a cascade's far end blended into the next (fraction of its depths)
    // The device clamps depth instead of clipping (VkPhysicalDeviceFeatures::depthClamp): a
    // cascade then draws casters between it and the light flattened onto its near plane, so its
    // depth range needs to hold only its own slice. Without it the near plane is pulled back
    // toward the light by the shadow distance instead (casters farther toward the light than that
    // are clipped).
    bool depth_clamp = true;
    // Unity's "screen space shadows": directional lights' shadows are made per pixel by a pass of
    // their own (PassId::ScreenShadows) that the lighting reads one texel of. false: the passes
    // that shade with them sample the cascades themselves (no depth pre-pass, no screen pass).
    bool screen_space = true;
    // Unity's tier setting "prefer 32-bit shadow maps": the depth maps are 32-bit float where the
    // device renders and samples them, else 16-bit unorm (half the memory and bandwidth). 16 bits
    // hold a cascade's slice (its depth range is its own, with depth clamp) to well under a texel's
    // bias; spot maps are perspective, so their precision falls off toward the range.
    bool prefer_32bit_maps = false;
};
enum class DeferredReflections : std::uint8_t { BuiltIn, NoSupport };
std::optional<LightingMode> lighting_mode_from_name(std::string_view name); // "volumes", "tiled"

struct TierSettings {
    int tier = 3;
    RenderingPath path = RenderingPath::Deferred;
    bool hdr = true;
    HdrFormat hdr_format = HdrFormat::Rgba16F;
    int brdf = 1; // Standard shader quality: 1 = high (BRDF1), 3 = low (BRDF3)
    bool probe_box_projection = true;
    bool probe_blending = true;
    bool cascaded_shadows = true; // false: one cascade whatever shadow_cascades says
    int shadow_cascades = 4;
    int shadow_resolution = 2048; // the directional lights' cascades
    ShadowQuality shadows = ShadowQuality::HardAndSoft;
    float shadow_distance = 150.0f;
    int spot_shadow_resolution = 1024;
    int point_shadow_resolution = 512;
    int soft_shadow_kernel = 5; // 3 or 5 texels
    // Unity's tier setting "screen space shadows" (ShadowSettings::screen_space): on at tier 3.
    // Below it the screen-space pass (~20 ms a light at 1280x720 on lavapipe) costs more than the
    // shading passes' own cascade taps.
    bool screen_space_shadows = true;
    // Unity's "prefer 32-bit shadow maps" (ShadowSettings::prefer_32bit_maps): off by default, as
    // in Unity's tier defaults. The Shadows scene at tier 3 holds two lights' four 2048x2048
    // cascades: 128 MiB in 32 bits, 64 MiB in 16.
    bool prefer_32bit_shadow_maps = false;
    DeferredReflections deferred_reflections = DeferredReflections::BuiltIn;
    LightingMode lighting = LightingMode::Volumes;
    // Unity's layout at tier 3, the fused composite below it (frame_plan.hpp, DeferredPasses).
    DeferredPasses deferred_passes = DeferredPasses::Unity;
    int msaa_samples = 4;      // forward only: deferred has no per-sample G-buffer
    int pixel_light_count = 4; // forward: per-pixel lights per object, main light included
};

// The defaults, from low-end (1) to high-end (3). Throws engine::Error for a tier outside 1..3.
TierSettings default_tier_settings(int tier);

// What the device offers, without Vulkan types (the backend fills it in).
struct DeviceCaps {
    enum class Class : std::uint8_t { Discrete, Integrated, Cpu, Other };
    Class device_class = Class::Discrete;
    std::uint32_t max_color_attachments = 8;
    std::uint32_t max_msaa_samples = 8;
    bool backend_executes_deferred = true; // the backend can run the G-buffer and light passes
    bool depth_clamp = true;               // see ShadowSettings::depth_clamp
    bool tiled_lighting = true;            // the backend can run LightingMode::Tiled (storage light buffers)
    bool hdr_r11g11b10 = true;             // HdrFormat::Rg11B10F: a blendable B10G11R11 colour target
};

// Discrete GPUs get tier 3, integrated and CPU devices tier 2, anything without 4 colour
// attachments tier 1 (as Unity sorts GPUs into tiers).
int default_tier_for(const DeviceCaps& caps);

class QualitySettings {
public:
    explicit QualitySettings(const DeviceCaps& caps);

    int active_tier() const { return emulated_ ? *emulated_ : default_tier_; }
    int default_tier() const { return default_tier_; }
    void emulate(std::optional<int> tier); // nullopt = back to the device's tier; throws for 0 or 4+
    const TierSettings& active() const { return tiers_[static_cast<std::size_t>(active_tier() - 1)]; }
    TierSettings& tier(int tier); // edit a tier's settings ("Use Defaults" off)
    const DeviceCaps& caps() const { return caps_; }

private:
    DeviceCaps caps_;
    int default_tier_;
    std::optional<int> emulated_;
    std::array<TierSettings, 3> tiers_;
};

// Per-run overrides, such as the demo's --path and --hdr flags (highest priority).
struct ViewOverrides {
    std::optional<RenderingPath> path;
    std::optional<bool> hdr;
    std::optional<HdrFormat> hdr_format;
    std::optional<int> brdf; // 1..3 (Standard shader quality); throws outside
    ShadowSwitch shadows = ShadowSwitch::Scene;
    std::optional<LightingMode> lighting;
    std::optional<DeferredPasses> deferred_passes;
    // Features' declared settings set by the user (--set NAME=VALUE, the panel); the others keep
    // their tier's default (feature_settings.hpp).
    SettingValues settings;
};

// The settings one camera renders with this frame.
struct ViewSettings {
    int tier = 3;
    RenderingPath requested_path = RenderingPath::Forward;
    RenderingPath path = RenderingPath::Forward;
    std::string fallback_reason; // empty unless `path` differs from `requested_path`
    bool hdr = false;
    HdrFormat hdr_format = HdrFormat::Rgba16F;
    std::string hdr_format_fallback_reason; // empty unless the asked-for HDR format cannot be used
    int msaa_samples = 1;
    int pixel_light_count = 4;
    DeferredReflections deferred_reflections = DeferredReflections::BuiltIn;
    LightingMode lighting = LightingMode::Volumes;
    std::string lighting_fallback_reason; // empty unless tiled lighting was asked for and cannot run
    DeferredPasses deferred_passes = DeferredPasses::Unity;
    bool probe_box_projection = true;
    bool probe_blending = true;
    int brdf = 1;
    ShadowSettings shadows;
    // Not tier settings: what the view shows (the scene view's draw mode) and its post AA.
    DebugView debug_view = DebugView::Shaded;
    bool fxaa = false;
    // A reflection probe (FramePlan::probes' order) whose prefiltered cube map, at this mip, the
    // frame shows as a cross in place of the image (the panel's look at a probe); -1: none.
    int shown_probe = -1;
    std::uint32_t shown_probe_mip = 0;
    // Every declared feature setting, resolved: the override, else the tier's default
    // (FramePlan::settings, where the features read them).
    SettingValues settings;
};

// Priority: overrides, then the camera's own path/HDR, then the tier. Deferred falls back to forward
// when the device has fewer than 4 colour attachments, the camera is orthographic, or the backend
// cannot run the deferred passes; `fallback_reason` says which. `settings` are the features'
// declarations (vulkan::declared_settings()) that `overrides.settings` is resolved against: an
// override of a setting they do not declare, or a bad value, is an engine::Error.
ViewSettings resolve_view_settings(const QualitySettings& quality, const scene::Camera& camera,
                                   const ViewOverrides& overrides = {}, std::span<const SettingDecl> settings = {});

// A capture's view settings from the camera's: the tier's shading, drawn forward in HDR without
// MSAA, shadows, a debug view or a shown probe map (Unity renders realtime probes through the
// forward path). The feature settings stay the camera's.
ViewSettings capture_view_settings(const ViewSettings& camera);

} // namespace engine::render
