// The demo's switches: keys and panel actions change DemoSettings through apply(), and the frame is
// planned from make_quality/make_overrides. CPU only.
#include <gtest/gtest.h>

#include "demo_controls.hpp"
#include "engine/render/quality_tiers.hpp"
#include "expect_error.hpp"

namespace game {
namespace {

using engine::platform::Key;
using engine::render::DebugView;
using engine::render::DeferredReflections;
using engine::render::RenderingPath;

Effect press(DemoSettings& settings, Key key, const FrameState& now = {}) {
    const std::optional<Action> action = key_action(key);
    EXPECT_TRUE(action.has_value()) << engine::platform::key_name(key);
    return action ? apply(settings, *action, now) : Effect{};
}

engine::render::DeviceCaps cpu_device() {
    engine::render::DeviceCaps caps;
    caps.device_class = engine::render::DeviceCaps::Class::Cpu;
    return caps;
}

TEST(DemoControls, FunctionKeysEmulateTiers) {
    DemoSettings settings;
    EXPECT_EQ(make_quality(settings, cpu_device()).active_tier(), 2); // the device's
    press(settings, Key::F1);
    EXPECT_EQ(make_quality(settings, cpu_device()).active_tier(), 1);
    press(settings, Key::F3);
    EXPECT_EQ(make_quality(settings, cpu_device()).active_tier(), 3);
    EXPECT_EQ(press(settings, Key::F2).summary, "tier 2");
    EXPECT_EQ(settings.tier, 2);
}

TEST(DemoControls, F4TogglesFromThePathTheLastFrameUsed) {
    DemoSettings settings;
    press(settings, Key::F4, {.path = RenderingPath::Deferred});
    EXPECT_EQ(settings.path, PathChoice::Forward);
    EXPECT_EQ(make_overrides(settings).path, RenderingPath::Forward);
    press(settings, Key::F4, {.path = RenderingPath::Forward});
    EXPECT_EQ(make_overrides(settings).path, RenderingPath::Deferred);
}

TEST(DemoControls, HTogglesHdrFromTheLastFrame) {
    DemoSettings settings;
    EXPECT_FALSE(make_overrides(settings).hdr.has_value()); // the tier's
    press(settings, Key::H, {.hdr = false});
    EXPECT_EQ(make_overrides(settings).hdr, true);
    press(settings, Key::H, {.hdr = true});
    EXPECT_EQ(make_overrides(settings).hdr, false);
}

TEST(DemoControls, RTogglesDeferredReflectionsOnTheActiveTier) {
    DemoSettings settings;
    settings.tier = 3;
    press(settings, Key::R, {.reflections = DeferredReflections::BuiltIn});
    EXPECT_EQ(make_quality(settings, cpu_device()).active().deferred_reflections, DeferredReflections::NoSupport);
    press(settings, Key::R, {.reflections = DeferredReflections::NoSupport});
    EXPECT_EQ(make_quality(settings, cpu_device()).active().deferred_reflections, DeferredReflections::BuiltIn);
}

TEST(DemoControls, VCyclesTheSceneViewsAndWraps) {
    DemoSettings settings;
    std::vector<DebugView> seen;
    for (int i = 0; i < engine::render::kSceneViewCount; ++i) {
        press(settings, Key::V);
        seen.push_back(settings.view);
    }
    EXPECT_EQ(seen.front(), DebugView::Albedo);
    EXPECT_EQ(seen[6], DebugView::LightOverdraw);
    EXPECT_EQ(seen[7], DebugView::ShadowCascades);
    EXPECT_EQ(seen.back(), DebugView::Shaded);
    // From a frame-debugger target view, V starts the cycle again.
    apply(settings, {ActionKind::SetView, static_cast<int>(DebugView::Rt2Alpha)}, {});
    press(settings, Key::V);
    EXPECT_EQ(settings.view, DebugView::Shaded);
}

TEST(DemoControls, PanelValuesReachTheActiveTier) {
    DemoSettings settings;
    settings.tier = 1;
    apply(settings, {ActionKind::SetMsaa, 4}, {});
    apply(settings, {ActionKind::SetPixelLights, 7}, {});
    const engine::render::QualitySettings quality = make_quality(settings, cpu_device());
    EXPECT_EQ(quality.active().msaa_samples, 4);
    EXPECT_EQ(quality.active().pixel_light_count, 7);
    apply(settings, {ActionKind::SetMsaa, 0}, {}); // back to the tier's
    EXPECT_EQ(make_quality(settings, cpu_device()).active().msaa_samples,
              engine::render::default_tier_settings(1).msaa_samples);
}

// The panel's lighting mode, BRDF and HDR format reach the view as overrides, and "the tier's"
// takes them back; out-of-range values are errors that change nothing.
TEST(DemoControls, LightingBrdfAndHdrFormatAreOverridesWithRanges) {
    DemoSettings settings;
    apply(settings, {ActionKind::SetLighting, static_cast<int>(engine::render::LightingMode::Tiled)}, {});
    apply(settings, {ActionKind::SetBrdf, 3}, {});
    apply(settings, {ActionKind::SetHdrFormat, static_cast<int>(engine::render::HdrFormat::Rg11B10F)}, {});
    engine::render::ViewOverrides overrides = make_overrides(settings);
    EXPECT_EQ(overrides.lighting, engine::render::LightingMode::Tiled);
    EXPECT_EQ(overrides.brdf, 3);
    EXPECT_EQ(overrides.hdr_format, engine::render::HdrFormat::Rg11B10F);
    apply(settings, {ActionKind::SetLighting, -1}, {});
    apply(settings, {ActionKind::SetBrdf, 0}, {});
    apply(settings, {ActionKind::SetHdrFormat, -1}, {});
    overrides = make_overrides(settings);
    EXPECT_FALSE(overrides.lighting.has_value());
    EXPECT_FALSE(overrides.brdf.has_value());
    EXPECT_FALSE(overrides.hdr_format.has_value());
    engine::testing::expect_error_containing([&] { apply(settings, {ActionKind::SetBrdf, 4}, {}); }, "BRDF 4");
    engine::testing::expect_error_containing(
        [&] {
            apply(settings, {ActionKind::SetLighting, 2}, {});
        },
        "lighting value 2");
    engine::testing::expect_error_containing(
        [&] {
            apply(settings, {ActionKind::SetHdrFormat, 5}, {});
        },
        "HDR format value 5");
    EXPECT_EQ(settings.brdf, 0);
}

TEST(DemoControls, SceneAndLightChangesAskForAReload) {
    DemoSettings settings;
    EXPECT_TRUE(apply(settings, {ActionKind::SetScene, 0, "manylights"}, {}).reload_scene);
    EXPECT_TRUE(apply(settings, {ActionKind::SetLights, 8}, {}).reload_scene);
    EXPECT_FALSE(apply(settings, {ActionKind::SetLights, 8}, {}).reload_scene); // unchanged
    EXPECT_EQ(settings.lights, 8);
}

TEST(DemoControls, OutOfRangeValuesAreErrorsAndChangeNothing) {
    DemoSettings settings;
    const DemoSettings before = settings;
    engine::testing::expect_error_containing([&] { apply(settings, {ActionKind::SetTier, 4}, {}); }, "tier 4");
    engine::testing::expect_error_containing([&] { apply(settings, {ActionKind::SetMsaa, 3}, {}); }, "MSAA 3");
    engine::testing::expect_error_containing(
        [&] {
            apply(settings, {ActionKind::SetLights, -1}, {});
        },
        "light count -1");
    EXPECT_EQ(settings.tier, before.tier);
    EXPECT_EQ(settings.msaa, before.msaa);
    EXPECT_EQ(settings.lights, before.lights);
}

TEST(DemoControls, ScreenshotQuitAndPanelKeys) {
    DemoSettings settings;
    EXPECT_TRUE(press(settings, Key::F12).screenshot);
    EXPECT_TRUE(press(settings, Key::Escape).quit);
    press(settings, Key::Tab);
    EXPECT_FALSE(settings.panel);
    EXPECT_FALSE(key_action(Key::W).has_value()); // the fly camera's
}

TEST(DemoControls, F5AndThePanelAskForProbeCapturesAndChangeNoSetting) {
    DemoSettings settings;
    const Effect all = press(settings, Key::F5);
    ASSERT_TRUE(all.recapture_probe.has_value());
    EXPECT_EQ(*all.recapture_probe, -1);
    EXPECT_FALSE(all.reload_scene);
    EXPECT_EQ(apply(settings, {ActionKind::RecaptureProbes, 2}, {}).recapture_probe, 2);
    EXPECT_FALSE(apply(settings, {ActionKind::SetTier, 1}, {}).recapture_probe.has_value());
    engine::testing::expect_error_containing(
        [&] {
            apply(settings, {ActionKind::RecaptureProbes, -2}, {});
        },
        "probe number below 0");
}

TEST(DemoControls, TheShownProbeAndItsMipAreSettingsWithRanges) {
    DemoSettings settings;
    apply(settings, {ActionKind::ShowProbe, 1}, {});
    apply(settings, {ActionKind::SetProbeMip, 4}, {});
    EXPECT_EQ(settings.shown_probe, 1);
    EXPECT_EQ(settings.shown_probe_mip, 4);
    apply(settings, {ActionKind::ShowProbe, -1}, {});
    EXPECT_EQ(settings.shown_probe, -1);
    engine::testing::expect_error_containing([&] { apply(settings, {ActionKind::SetProbeMip, 7}, {}); }, "mip 7");
    EXPECT_EQ(settings.shown_probe_mip, 4);
}

TEST(DemoControls, ScriptParsesKeysAtFrames) {
    const std::vector<ScriptedKey> keys = parse_script("F1@5,F4@10,V@15,F12@29");
    ASSERT_EQ(keys.size(), 4u);
    EXPECT_EQ(keys[0].key, Key::F1);
    EXPECT_EQ(keys[0].frame, 5);
    EXPECT_EQ(keys[3].key, Key::F12);
    EXPECT_EQ(keys[3].frame, 29);
    EXPECT_TRUE(parse_script("").empty());
}

TEST(DemoControls, BadScriptsNameTheEntry) {
    engine::testing::expect_error_containing([] { parse_script("F1@5,X@3"); }, "'X@3'");
    engine::testing::expect_error_containing([] { parse_script("F1"); }, "KEY@FRAME");
    engine::testing::expect_error_containing([] { parse_script("F1@-2"); }, "'F1@-2'");
    engine::testing::expect_error_containing([] { parse_script("F1@5,"); }, "entry ''");
}

TEST(DemoControls, SizeIsTwoSidesFromOneTo16384) {
    const std::optional<OutputSize> size = parse_size("1280x720");
    ASSERT_TRUE(size.has_value());
    EXPECT_EQ(size->width, 1280u);
    EXPECT_EQ(size->height, 720u);
    EXPECT_TRUE(parse_size("1x1").has_value());
    EXPECT_TRUE(parse_size("16384x16384").has_value());
    for (const char* bad : {"", "x", "banana", "0x10", "10x0", "16385x10", "65536x65536", "99999999999x1", "-5x5",
                            "+5x5", " 5x5", "5x5 ", "5X5", "5x5x5", "5.0x5"}) {
        EXPECT_FALSE(parse_size(bad).has_value()) << "'" << bad << "'";
    }
}

TEST(DemoControls, SettingsFromOptionsRejectAnUnknownView) {
    DemoOptions options;
    options.view = "rt2-alpha";
    EXPECT_EQ(settings_from(options).view, DebugView::Rt2Alpha);
    options.view = "sparkles";
    engine::testing::expect_error_containing([&] { settings_from(options); }, "--view sparkles");
}

} // namespace
} // namespace game
