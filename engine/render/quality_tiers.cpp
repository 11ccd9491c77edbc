#include "engine/render/quality_tiers.hpp"

#include <algorithm>

#include "engine/core/error.hpp"

namespace engine::render {
namespace {

void check_tier(int tier) {
    if (tier < 1 || tier > 3) throw Error("quality tier " + std::to_string(tier), "tiers are 1, 2 and 3");
}

} // namespace

std::string_view shadow_switch_name(ShadowSwitch s) {
    switch (s) {
        case ShadowSwitch::On:
            return "on";
        case ShadowSwitch::Off:
            return "off";
        case ShadowSwitch::Scene:
            break;
    }
    return "scene";
}

std::optional<ShadowSwitch> shadow_switch_from_name(std::string_view name) {
    for (const ShadowSwitch s : {ShadowSwitch::Scene, ShadowSwitch::On, ShadowSwitch::Off}) {
        if (shadow_switch_name(s) == name) return s;
    }
    return std::nullopt;
}

TierSettings default_tier_settings(int tier) {
    check_tier(tier);
    TierSettings s;
    s.tier = tier;
    switch (tier) {
        case 1: // low end: forward, LDR, the cheapest BRDF, no probe blending, no cascades
            s.path = RenderingPath::Forward;
            s.hdr = false;
            s.brdf = 3;
            s.probe_box_projection = false;
            s.probe_blending = false;
            s.cascaded_shadows = false;
            s.shadow_cascades = 1;
            s.shadow_resolution = 512;
            s.shadows = ShadowQuality::HardOnly;
            s.shadow_distance = 40.0f;
            s.spot_shadow_resolution = 256;
            s.point_shadow_resolution = 128;
            s.screen_space_shadows = false;
            s.msaa_samples = 1;
            s.pixel_light_count = 2;
            s.deferred_passes = DeferredPasses::Fused;
            break;
        case 2: // mid: deferred in LDR (the logarithmic light buffer), two cascades
            s.path = RenderingPath::Deferred;
            s.hdr = false;
            s.brdf = 2;
            s.shadow_cascades = 2;
            s.shadow_resolution = 1024;
            s.shadow_distance = 70.0f;
            s.spot_shadow_resolution = 512;
            s.point_shadow_resolution = 256;
            s.soft_shadow_kernel = 3;
            s.screen_space_shadows = false;
            s.msaa_samples = 2;
            s.pixel_light_count = 4;
            s.deferred_passes = DeferredPasses::Fused;
            break;
        default: // high end: deferred in HDR, BRDF1, four cascades
            s.path = RenderingPath::Deferred;
            s.hdr = true;
            s.brdf = 1;
            s.shadow_cascades = 4;
            s.shadow_resolution = 2048;
            s.msaa_samples = 4;
            s.pixel_light_count = 4;
            break;
    }
    return s;
}

std::optional<LightingMode> lighting_mode_from_name(std::string_view name) {
    if (name == "volumes") return LightingMode::Volumes;
    if (name == "tiled") return LightingMode::Tiled;
    return std::nullopt;
}

int default_tier_for(const DeviceCaps& caps) {
    if (caps.max_color_attachments < 4) return 1;
    return caps.device_class == DeviceCaps::Class::Discrete ? 3 : 2;
}

QualitySettings::QualitySettings(const DeviceCaps& caps)
    : caps_(caps),
      default_tier_(default_tier_for(caps)),
      tiers_{default_tier_settings(1), default_tier_settings(2), default_tier_settings(3)} {}

void QualitySettings::emulate(std::optional<int> tier) {
    if (tier) check_tier(*tier);
    emulated_ = tier;
}

TierSettings& QualitySettings::tier(int tier) {
    check_tier(tier);
    return tiers_[static_cast<std::size_t>(tier - 1)];
}

ViewSettings resolve_view_settings(const QualitySettings& quality, const scene::Camera& camera,
                                   const ViewOverrides& overrides, std::span<const SettingDecl> settings) {
    const TierSettings& tier = quality.active();
    const DeviceCaps& caps = quality.caps();
    ViewSettings v;
    v.tier = tier.tier;
    v.requested_path = tier.path;
    if (camera.path == scene::RenderingPathOverride::Forward) v.requested_path = RenderingPath::Forward;
    if (camera.path == scene::RenderingPathOverride::Deferred) v.requested_path = RenderingPath::Deferred;
    if (overrides.path) v.requested_path = *overrides.path;
    v.path = v.requested_path;
    if (v.path == RenderingPath::Deferred) {
        if (caps.max_color_attachments < 4) {
            v.fallback_reason = "the device has " + std::to_string(caps.max_color_attachments) +
                                " colour attachments; deferred shading needs 4 G-buffer targets";
        } else if (camera.orthographic) {
            v.fallback_reason = "the camera is orthographic; deferred shading renders it forward, as Unity does";
        } else if (!caps.backend_executes_deferred) {
            v.fallback_reason =
                "the device lacks what the deferred passes need (G-buffer formats or a sampleable depth)";
        }
        if (!v.fallback_reason.empty()) v.path = RenderingPath::Forward;
    }
    // The camera's HDR flag is the base (Unity's Camera.allowHDR), the tier can switch it off, and
    // an explicit override wins over both.
    v.hdr = overrides.hdr.value_or(camera.hdr && tier.hdr);
    v.hdr_format = overrides.hdr_format.value_or(tier.hdr_format);
    if (v.hdr_format == HdrFormat::Rg11B10F && !caps.hdr_r11g11b10) {
        v.hdr_format = HdrFormat::Rgba16F;
        v.hdr_format_fallback_reason =
            "the device cannot blend, sample and store R11G11B10F (B10G11R11_UFLOAT_PACK32): RGBA16F instead";
    }
    v.msaa_samples = v.path == RenderingPath::Forward
                         ? std::clamp(tier.msaa_samples, 1, static_cast<int>(caps.max_msaa_samples))
                         : 1;
    v.pixel_light_count = std::max(1, tier.pixel_light_count);
    v.deferred_reflections = tier.deferred_reflections;
    v.lighting = overrides.lighting.value_or(tier.lighting);
    if (v.lighting == LightingMode::Tiled && !caps.tiled_lighting) {
        v.lighting = LightingMode::Volumes;
        v.lighting_fallback_reason = "the device cannot write the light buffer from a compute shader (storage images)";
    }
    v.deferred_passes = overrides.deferred_passes.value_or(tier.deferred_passes);
    v.probe_box_projection = tier.probe_box_projection;
    v.probe_blending = tier.probe_blending;
    v.brdf = overrides.brdf.value_or(tier.brdf);
    if (v.brdf < 1 || v.brdf > 3) {
        throw Error("BRDF " + std::to_string(v.brdf), "the Standard shader's BRDFs are 1, 2 and 3");
    }
    ShadowSettings& shadows = v.shadows;
    shadows.quality = tier.shadows;
    shadows.lights = overrides.shadows;
    shadows.distance = tier.shadow_distance;
    shadows.cascades = tier.cascaded_shadows ? tier.shadow_cascades : 1;
    // Tier sizes edited to nonsense are kept to what a map can be: 16 texels and even.
    const auto map_size = [](int texels) { return static_cast<std::uint32_t>(std::max(16, texels) & ~1); };
    shadows.directional_resolution = map_size(tier.shadow_resolution);
    shadows.spot_resolution = map_size(tier.spot_shadow_resolution);
    shadows.point_resolution = map_size(tier.point_shadow_resolution);
    shadows.soft_kernel = tier.soft_shadow_kernel >= 5 ? 5 : 3;
    shadows.depth_clamp = caps.depth_clamp;
    shadows.screen_space = tier.screen_space_shadows;
    shadows.prefer_32bit_maps = tier.prefer_32bit_shadow_maps;
    v.settings = resolve_settings(settings, tier.tier, overrides.settings);
    return v;
}

ViewSettings capture_view_settings(const ViewSettings& camera) {
    ViewSettings capture = camera;
    capture.requested_path = RenderingPath::Forward;
    capture.path = RenderingPath::Forward;
    capture.fallback_reason.clear();
    capture.hdr = true;
    capture.hdr_format = HdrFormat::Rgba16F; // the environment maps' own format
    capture.msaa_samples = 1;
    capture.shadows.lights = ShadowSwitch::Off;
    capture.debug_view = DebugView::Shaded;
    capture.fxaa = false;
    capture.shown_probe = -1; // a capture shows its image
    return capture;
}

} // namespace engine::render
