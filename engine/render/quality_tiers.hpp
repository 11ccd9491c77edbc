#pragma once
// Quality tiers (Unity's Graphics settings, tiers 1-3) and how a view's settings are resolved from
// the tier, the camera's own overrides and what the device can do. The editor's "graphics
// emulation" is QualitySettings::emulate(tier): it takes effect on the next planned frame.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "engine/render/frame_plan.hpp"
#include "engine/scene/camera.hpp"

namespace engine::render {

enum class HdrFormat : std::uint8_t { Rgba16F, Rg11B10F };
enum class DeferredReflections : std::uint8_t { BuiltIn, NoSupport };

struct TierSettings {
    int tier = 3;
    RenderingPath path = RenderingPath::Deferred;
    bool hdr = true;
    HdrFormat hdr_format = HdrFormat::Rgba16F;
    int brdf = 1; // Standard shader quality: 1 = high (BRDF1), 3 = low (BRDF3)
    bool probe_box_projection = true;
    bool probe_blending = true;
    bool cascaded_shadows = true;
    int shadow_cascades = 4;
    int shadow_resolution = 2048;
    DeferredReflections deferred_reflections = DeferredReflections::BuiltIn;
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
};

// The settings one camera renders with this frame.
struct ViewSettings {
    int tier = 3;
    RenderingPath requested_path = RenderingPath::Forward;
    RenderingPath path = RenderingPath::Forward;
    std::string fallback_reason; // empty unless `path` differs from `requested_path`
    bool hdr = false;
    HdrFormat hdr_format = HdrFormat::Rgba16F;
    int msaa_samples = 1;
    int pixel_light_count = 4;
    DeferredReflections deferred_reflections = DeferredReflections::BuiltIn;
    bool probe_box_projection = true;
    bool probe_blending = true;
    int brdf = 1;
    // Not tier settings: what the view shows (the scene view's draw mode) and its post AA.
    DebugView debug_view = DebugView::Shaded;
    bool fxaa = false;
};

// Priority: overrides, then the camera's own path/HDR, then the tier. Deferred falls back to forward
// when the device has fewer than 4 colour attachments, the camera is orthographic, or the backend
// cannot run the deferred passes; `fallback_reason` says which.
ViewSettings resolve_view_settings(const QualitySettings& quality, const scene::Camera& camera,
                                   const ViewOverrides& overrides = {});

} // namespace engine::render
