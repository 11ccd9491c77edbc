// The demo scene rendered headless on lavapipe with validation on, through the engine's render
// harness (tests/support/render_harness.hpp, as the demo's run loop renders it), compared with
// goldens under tests/goldens (regenerate with ENGINE_UPDATE_GOLDENS=1, then look); batching and
// MSAA against the plain image; the shadow map cache and reflection probe captures over frames.
// (The demo's report and frame debugger: tests/game/demo_report_test.cpp.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>

#include "engine/assets/gltf_writer.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "golden_image.hpp"
#include "render_harness.hpp"

namespace {

using engine::render::RenderingPath;
using engine::testing::render_scene;
using engine::testing::RenderRun;
using engine::testing::RenderSettings;

// The same driver renders the same pixels; the slack covers other lavapipe/LLVM builds.
constexpr engine::testing::ImageTolerance kTolerance{.max_channel_difference = 3, .max_fraction_off = 0.002};

// The forward path: the goldens below are forward images (deferred_render_test.cpp has the deferred ones).
RenderSettings small_headless(bool hdr) {
    RenderSettings settings;
    settings.frames = 2;
    settings.path = RenderingPath::Forward;
    settings.hdr = hdr;
    return settings;
}

class DemoRender : public ::testing::TestWithParam<bool> {};

TEST_P(DemoRender, MatchesGoldenWithoutValidationErrors) {
    const bool hdr = GetParam();
    const RenderRun run = render_scene("demo", small_headless(hdr));
    EXPECT_EQ(run.validation_errors, 0u);
    ASSERT_EQ(run.image.width, 160u);
    ASSERT_EQ(run.image.height, 90u);

    // Not blank: a lit scene has many distinct colours.
    std::set<std::uint32_t> colours;
    for (std::size_t p = 0; p < run.image.pixels.size(); p += 4) {
        colours.insert(run.image.pixels[p] | run.image.pixels[p + 1] << 8 | run.image.pixels[p + 2] << 16);
    }
    EXPECT_GT(colours.size(), 200u);

    const auto comparison =
        engine::testing::compare_with_golden(run.image, hdr ? "demo_forward_hdr" : "demo_forward_ldr", kTolerance);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

INSTANTIATE_TEST_SUITE_P(LdrAndHdr, DemoRender, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Hdr" : "Ldr"; });

// Batching changes how the frame is drawn, never what it shows: instancing, dynamic batching
// (CPU-transformed vertices) and one draw per object must give the same image.
TEST(DemoRender, BatchingDoesNotChangeTheImage) {
    for (const char* scene : {"demo", "shadows"}) {
        RenderSettings settings = small_headless(false);
        settings.path = RenderingPath::Forward;
        settings.instancing = false;
        settings.dynamic_batching = false;
        const RenderRun unbatched = render_scene(scene, settings);
        for (const auto& [instancing, dynamic] :
             {std::pair{true, false}, std::pair{false, true}, std::pair{true, true}}) {
            settings.instancing = instancing;
            settings.dynamic_batching = dynamic;
            const RenderRun batched = render_scene(scene, settings);
            EXPECT_EQ(batched.validation_errors, 0u);
            EXPECT_LE(batched.plan.draw_call_count(), unbatched.plan.draw_call_count());
            const auto comparison = engine::testing::compare_images(
                batched.image, unbatched.image, {.max_channel_difference = 2, .max_fraction_off = 0.001}, nullptr);
            EXPECT_TRUE(comparison.passed)
                << scene << " instancing " << instancing << " dynamic " << dynamic << ": " << comparison.message;
        }
    }
}

// Forward MSAA (tier 3's 4x, or --msaa): the same scene, smoother edges, no validation errors.
TEST(DemoRender, ForwardMsaaSmoothsEdgesOnly) {
    RenderSettings settings = small_headless(false);
    settings.path = RenderingPath::Forward;
    settings.msaa = 1;
    const RenderRun aliased = render_scene("demo", settings);
    settings.msaa = 4;
    const RenderRun smoothed = render_scene("demo", settings);
    EXPECT_EQ(smoothed.validation_errors, 0u);
    EXPECT_EQ(smoothed.plan.msaa_samples, 4);
    // Interiors are untouched: most pixels are identical; edges change.
    const auto same = engine::testing::compare_images(smoothed.image, aliased.image,
                                                      {.max_channel_difference = 2, .max_fraction_off = 0.15}, nullptr);
    EXPECT_TRUE(same.passed) << same.message;
    const auto identical = engine::testing::compare_images(
        smoothed.image, aliased.image, {.max_channel_difference = 0, .max_fraction_off = 0.0}, nullptr);
    EXPECT_FALSE(identical.passed) << "4x MSAA changed no pixel";
}

// Cached shadow maps over frames: the spotlights scene with every light's shadows on. From the
// second frame on no spot map is drawn (the backend keeps them), and the picture is the first
// frame's, which drew them all.
TEST(ShadowMapCache, AStaticSpotSceneDrawsItsMapsOnceAndLooksTheSame) {
    RenderSettings settings;
    settings.path = RenderingPath::Deferred;
    settings.shadows = engine::render::ShadowSwitch::On;
    settings.frames = 1;
    const RenderRun once = render_scene("spotlights", settings);
    settings.frames = 3;
    const RenderRun thrice = render_scene("spotlights", settings);
    using engine::render::MapUpdate;
    using engine::render::ShadowMapKind;
    ASSERT_EQ(once.plan.views.size(), 11u) << "one map per spot light, after the camera";
    EXPECT_EQ(once.plan.shadow_map_layers[std::size_t(ShadowMapKind::Spot)], 10u) << "one spot array, a layer each";
    EXPECT_EQ(once.plan.shadow_map_layers[std::size_t(ShadowMapKind::Cascades)], 0u);
    ASSERT_EQ(thrice.plan.views.size(), 11u);
    for (std::uint32_t view = 1; view <= 10; ++view) {
        EXPECT_EQ(once.plan.views[view].update, MapUpdate::First);
        EXPECT_TRUE(engine::testing::drew_depth_view(once.result, view));
        EXPECT_EQ(thrice.plan.views[view].update, MapUpdate::Unchanged);
        EXPECT_FALSE(engine::testing::drew_depth_view(thrice.result, view));
    }
    EXPECT_LT(thrice.plan.draw_call_count(), once.plan.draw_call_count());
    EXPECT_EQ(thrice.image.pixels, once.image.pixels) << "the kept maps shadow as the drawn ones did";
    EXPECT_EQ(once.validation_errors + thrice.validation_errors, 0u);
}

// Capture on demand: the Reflections scene's three baked probes are captured whole on the first
// frame and never again, until every probe is asked for again on frame 2 (the demo's F5, the
// panel's "capture all again"): then all three again, six faces and a prefilter each, and the
// picture is the same (the scene did not change).
TEST(ProbeCapture, BakedProbesAreCapturedOnceAndAgainOnDemand) {
    RenderSettings settings;
    settings.frames = 4;
    settings.path = RenderingPath::Deferred;
    const RenderRun plain = render_scene("reflections", settings);
    settings.recapture_probes_at = {2};
    const RenderRun again = render_scene("reflections", settings);
    const auto& first = plain.probe_updates;
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].frame, 0);
    EXPECT_EQ(first[0].faces, 18u);
    EXPECT_EQ(first[0].prefilters, 3u);
    const auto& updates = again.probe_updates;
    ASSERT_EQ(updates.size(), 2u);
    EXPECT_EQ(updates[1].frame, 2);
    EXPECT_EQ(updates[1].faces, 18u);
    EXPECT_EQ(updates[1].prefilters, 3u);
    EXPECT_EQ(again.image.pixels, plain.image.pixels);
    EXPECT_EQ(plain.validation_errors + again.validation_errors, 0u);
}

// Unity's time slicing: a realtime, every-frame probe sliced by face (from a scene file, as a user
// would set it) captures one face a frame and is prefiltered with every sixth; until its first
// prefilter it reflects the sky.
TEST(ProbeCapture, ARealtimeProbeSlicedByFaceCapturesOneFaceAFrame) {
    engine::assets::SceneAsset asset = engine::testing::scene_asset("reflections-one-probe");
    int probes = 0;
    for (engine::assets::NodeAsset& node : asset.nodes) {
        if (!node.probe) continue;
        node.probe->type = engine::scene::ProbeType::Realtime;
        node.probe->refresh = engine::scene::ProbeRefresh::EveryFrame;
        node.probe->time_slicing = engine::scene::ProbeTimeSlicing::IndividualFaces;
        ++probes;
    }
    ASSERT_EQ(probes, 1);
    const std::string path = engine::testing::output_path("realtime_probe.gltf");
    engine::assets::write_gltf(asset, path);
    RenderSettings settings;
    settings.frames = 8;
    settings.path = RenderingPath::Deferred;
    const RenderRun run = render_scene(path, settings);
    const auto& updates = run.probe_updates;
    ASSERT_EQ(updates.size(), 8u);
    for (int frame = 0; frame < 8; ++frame) {
        EXPECT_EQ(updates[frame].frame, frame);
        EXPECT_EQ(updates[frame].faces, 1u) << "frame " << frame;
        EXPECT_EQ(updates[frame].prefilters, frame % 6 == 5 ? 1u : 0u) << "frame " << frame;
    }
    EXPECT_EQ(run.validation_errors, 0u);
}

} // namespace
