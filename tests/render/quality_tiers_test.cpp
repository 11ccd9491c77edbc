// Tier defaults, graphics emulation and the rules that resolve a camera's path and HDR.
#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "engine/render/quality_tiers.hpp"

namespace engine::render {
namespace {

TEST(QualityTiers, EachTierHasItsOwnPathHdrAndQuality) {
    EXPECT_EQ(default_tier_settings(1).path, RenderingPath::Forward);
    EXPECT_FALSE(default_tier_settings(1).hdr);
    EXPECT_EQ(default_tier_settings(1).brdf, 3);
    EXPECT_EQ(default_tier_settings(2).path, RenderingPath::Deferred);
    EXPECT_FALSE(default_tier_settings(2).hdr);
    EXPECT_EQ(default_tier_settings(3).path, RenderingPath::Deferred);
    EXPECT_TRUE(default_tier_settings(3).hdr);
    EXPECT_GT(default_tier_settings(3).shadow_resolution, default_tier_settings(1).shadow_resolution);
    EXPECT_THROW(default_tier_settings(0), Error);
    EXPECT_THROW(default_tier_settings(4), Error);
}

TEST(QualityTiers, TheDefaultTierFollowsTheDevice) {
    EXPECT_EQ(default_tier_for({.device_class = DeviceCaps::Class::Discrete}), 3);
    EXPECT_EQ(default_tier_for({.device_class = DeviceCaps::Class::Integrated}), 2);
    EXPECT_EQ(default_tier_for({.device_class = DeviceCaps::Class::Cpu}), 2);
    EXPECT_EQ(default_tier_for({.device_class = DeviceCaps::Class::Discrete, .max_color_attachments = 2}), 1);
}

TEST(QualityTiers, EmulationSwitchesTheActiveTierAndBack) {
    QualitySettings quality({.device_class = DeviceCaps::Class::Discrete});
    EXPECT_EQ(quality.active_tier(), 3);
    quality.emulate(1);
    EXPECT_EQ(quality.active_tier(), 1);
    EXPECT_EQ(quality.active().path, RenderingPath::Forward);
    quality.emulate(std::nullopt);
    EXPECT_EQ(quality.active_tier(), 3);
    EXPECT_THROW(quality.emulate(5), Error);
}

TEST(QualityTiers, CameraAndOverridesChooseThePath) {
    QualitySettings quality({.device_class = DeviceCaps::Class::Discrete});
    scene::Camera camera;
    EXPECT_EQ(resolve_view_settings(quality, camera).path, RenderingPath::Deferred);
    camera.path = scene::RenderingPathOverride::Forward;
    EXPECT_EQ(resolve_view_settings(quality, camera).path, RenderingPath::Forward);
    EXPECT_EQ(resolve_view_settings(quality, camera, {.path = RenderingPath::Deferred}).path, RenderingPath::Deferred);
}

TEST(QualityTiers, DeferredFallsBackToForwardAndSaysWhy) {
    scene::Camera camera;
    QualitySettings few_targets({.device_class = DeviceCaps::Class::Discrete, .max_color_attachments = 2});
    few_targets.emulate(3);
    ViewSettings v = resolve_view_settings(few_targets, camera);
    EXPECT_EQ(v.requested_path, RenderingPath::Deferred);
    EXPECT_EQ(v.path, RenderingPath::Forward);
    EXPECT_NE(v.fallback_reason.find("colour attachments"), std::string::npos) << v.fallback_reason;

    QualitySettings quality({.device_class = DeviceCaps::Class::Discrete});
    camera.orthographic = true;
    v = resolve_view_settings(quality, camera);
    EXPECT_EQ(v.path, RenderingPath::Forward);
    EXPECT_NE(v.fallback_reason.find("orthographic"), std::string::npos) << v.fallback_reason;

    camera.orthographic = false;
    EXPECT_TRUE(resolve_view_settings(quality, camera).fallback_reason.empty());
}

TEST(QualityTiers, HdrNeedsTheCameraAndTheTierUnlessOverridden) {
    QualitySettings quality({.device_class = DeviceCaps::Class::Discrete});
    scene::Camera camera;
    camera.hdr = true;
    EXPECT_TRUE(resolve_view_settings(quality, camera).hdr);
    quality.emulate(2); // LDR tier
    EXPECT_FALSE(resolve_view_settings(quality, camera).hdr);
    EXPECT_TRUE(resolve_view_settings(quality, camera, {.hdr = true}).hdr);
    camera.hdr = false;
    quality.emulate(3);
    EXPECT_FALSE(resolve_view_settings(quality, camera).hdr);
}

// The tier's BRDF, HDR format and lighting mode reach the view; overrides win; a device that
// cannot run tiled lighting or blend R11G11B10F gets the volumes and RGBA16F, with the reason.
TEST(QualityTiers, BrdfHdrFormatAndLightingFollowTheTierAndTheDevice) {
    QualitySettings quality(DeviceCaps{.device_class = DeviceCaps::Class::Discrete});
    const scene::Camera camera;
    EXPECT_EQ(resolve_view_settings(quality, camera).brdf, 1);
    quality.emulate(1);
    EXPECT_EQ(resolve_view_settings(quality, camera).brdf, 3);
    EXPECT_EQ(resolve_view_settings(quality, camera, {.brdf = 2}).brdf, 2);
    EXPECT_THROW(resolve_view_settings(quality, camera, {.brdf = 4}), Error);
    quality.tier(1).hdr_format = HdrFormat::Rg11B10F;
    quality.tier(1).lighting = LightingMode::Tiled;
    ViewSettings v = resolve_view_settings(quality, camera);
    EXPECT_EQ(v.hdr_format, HdrFormat::Rg11B10F);
    EXPECT_EQ(v.lighting, LightingMode::Tiled);
    EXPECT_TRUE(v.lighting_fallback_reason.empty());
    EXPECT_EQ(resolve_view_settings(quality, camera, {.lighting = LightingMode::Volumes}).lighting,
              LightingMode::Volumes);

    QualitySettings limited(DeviceCaps{.tiled_lighting = false, .hdr_r11g11b10 = false});
    limited.tier(limited.active_tier()).hdr_format = HdrFormat::Rg11B10F;
    v = resolve_view_settings(limited, camera, {.lighting = LightingMode::Tiled});
    EXPECT_EQ(v.lighting, LightingMode::Volumes);
    EXPECT_NE(v.lighting_fallback_reason.find("storage"), std::string::npos) << v.lighting_fallback_reason;
    EXPECT_EQ(v.hdr_format, HdrFormat::Rgba16F);
}

TEST(QualityTiers, MsaaIsForwardOnly) {
    QualitySettings quality({.device_class = DeviceCaps::Class::Discrete});
    scene::Camera camera;
    EXPECT_EQ(resolve_view_settings(quality, camera).msaa_samples, 1); // deferred
    EXPECT_EQ(resolve_view_settings(quality, camera, {.path = RenderingPath::Forward}).msaa_samples, 4);
}

} // namespace
} // namespace engine::render
