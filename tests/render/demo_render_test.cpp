// The demo scene rendered headless on lavapipe through the demo's own code, with validation on,
// compared with goldens under tests/goldens (regenerate with ENGINE_UPDATE_GOLDENS=1, then look).
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "builtin_scenes.hpp"
#include "demo_app.hpp"
#include "engine/assets/gltf_writer.hpp"
#include "golden_image.hpp"
#include "headless_demo.hpp"

namespace game {
namespace {

// The same driver renders the same pixels; the slack covers other lavapipe/LLVM builds.
constexpr engine::testing::ImageTolerance kTolerance{.max_channel_difference = 3, .max_fraction_off = 0.002};

// The forward path: the goldens below are forward images (deferred_render_test.cpp has the deferred ones).
DemoOptions small_headless(bool hdr) {
    DemoOptions options = engine::testing::headless_demo("demo", 2);
    options.path = PathChoice::Forward;
    options.hdr = hdr;
    return options;
}

class DemoRender : public ::testing::TestWithParam<bool> {};

TEST_P(DemoRender, MatchesGoldenWithoutValidationErrors) {
    const bool hdr = GetParam();
    const DemoRun run = run_demo(small_headless(hdr));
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
        DemoOptions options = small_headless(false);
        options.scene = scene;
        options.path = PathChoice::Forward;
        options.instancing = false;
        options.dynamic_batching = false;
        const DemoRun unbatched = run_demo(options);
        for (const auto& [instancing, dynamic] :
             {std::pair{true, false}, std::pair{false, true}, std::pair{true, true}}) {
            options.instancing = instancing;
            options.dynamic_batching = dynamic;
            const DemoRun batched = run_demo(options);
            EXPECT_EQ(batched.validation_errors, 0u);
            EXPECT_LE(batched.report["drawCalls"]["total"].get<int>(),
                      unbatched.report["drawCalls"]["total"].get<int>());
            const auto comparison = engine::testing::compare_images(
                batched.image, unbatched.image, {.max_channel_difference = 2, .max_fraction_off = 0.001}, nullptr);
            EXPECT_TRUE(comparison.passed)
                << scene << " instancing " << instancing << " dynamic " << dynamic << ": " << comparison.message;
        }
    }
}

// Forward MSAA (tier 3's 4x, or --msaa): the same scene, smoother edges, no validation errors.
TEST(DemoRender, ForwardMsaaSmoothsEdgesOnly) {
    DemoOptions options = small_headless(false);
    options.path = PathChoice::Forward;
    options.msaa = 1;
    const DemoRun aliased = run_demo(options);
    options.msaa = 4;
    const DemoRun smoothed = run_demo(options);
    EXPECT_EQ(smoothed.validation_errors, 0u);
    EXPECT_EQ(smoothed.report["msaaSamples"], 4);
    // Interiors are untouched: most pixels are identical; edges change.
    const auto same = engine::testing::compare_images(smoothed.image, aliased.image,
                                                      {.max_channel_difference = 2, .max_fraction_off = 0.15}, nullptr);
    EXPECT_TRUE(same.passed) << same.message;
    const auto identical = engine::testing::compare_images(
        smoothed.image, aliased.image, {.max_channel_difference = 0, .max_fraction_off = 0.0}, nullptr);
    EXPECT_FALSE(identical.passed) << "4x MSAA changed no pixel";
}

TEST(DemoReport, CarriesTheFieldsToolsRead) {
    const DemoRun run = run_demo(small_headless(false));
    const nlohmann::json& r = run.report;
    EXPECT_EQ(r["scene"], "demo");
    EXPECT_EQ(r["path"], "forward");
    EXPECT_FALSE(r.contains("pathFallbackReason")); // forward was asked for
    EXPECT_EQ(r["hdr"], false);
    EXPECT_EQ(r["width"], 160);
    EXPECT_EQ(r["height"], 90);
    EXPECT_FALSE(r["device"].get<std::string>().empty());
    EXPECT_EQ(r["validationErrors"], 0);
    // 13 objects: the floor, three cubes and a sphere of their own materials, and 8 stones of one
    // material, 7 instanced plus a mirrored one (different winding) -> 7 forward base draws.
    EXPECT_EQ(r["stats"]["visibleObjects"], 13);
    EXPECT_EQ(r["drawCalls"]["byPass"]["forwardBase"], 7);
    EXPECT_EQ(r["drawCalls"]["byPass"]["skybox"], 1);
    EXPECT_EQ(r["drawCalls"]["total"], 8);
    ASSERT_EQ(r["events"].size(), 8u);
    EXPECT_EQ(r["events"][0]["breakReason"], "first draw in the pass");
    EXPECT_GT(r["timings"]["frameMsMedian"].get<double>(), 0.0);
    EXPECT_GT(r["timings"]["cpuFrameMs"].get<double>(), 0.0);
}

// lavapipe is a CPU device: tier 2, deferred in LDR, which the backend executes (no fallback).
TEST(DemoReport, TheDefaultTierRendersDeferred) {
    DemoOptions options = small_headless(false);
    options.path = PathChoice::UseTier;
    const DemoRun run = run_demo(options);
    const nlohmann::json& r = run.report;
    EXPECT_EQ(r["tier"], 2);
    EXPECT_EQ(r["path"], "deferred");
    EXPECT_FALSE(r.contains("pathFallbackReason")) << r.value("pathFallbackReason", "");
    EXPECT_EQ(r["validationErrors"], 0);
    // The same 7 batches fill the G-buffer; one reflection draw (the sky, no probes), one
    // directional light, the LDR final pass and the sky.
    EXPECT_EQ(r["drawCalls"]["byPass"]["gbuffer"], 7);
    EXPECT_EQ(r["drawCalls"]["byPass"]["reflections"], 1);
    EXPECT_EQ(r["drawCalls"]["byPass"]["lights"], 1);
    EXPECT_EQ(r["drawCalls"]["byPass"]["final"], 1);
    EXPECT_EQ(r["drawCalls"]["byPass"]["skybox"], 1);
    EXPECT_EQ(r["drawCalls"]["total"], 11);
    // The G-buffer as the report states it: four colour targets + depth/stencil, 160 bits in LDR.
    ASSERT_TRUE(r.contains("gbuffer"));
    EXPECT_EQ(r["gbuffer"]["targets"].size(), 5u);
    EXPECT_EQ(r["gbuffer"]["targets"][2], "A2B10G10R10_UNORM_PACK32");
    // D24S8 where the device has it (lavapipe does): 160 / 192; D32S8 adds 8 bits.
    const int depth_extra = r["gbuffer"]["targets"][4] == "D24_UNORM_S8_UINT" ? 0 : 8;
    EXPECT_EQ(r["gbuffer"]["bitsPerPixel"], 160 + depth_extra);
    options.hdr = true;
    const DemoRun hdr = run_demo(options);
    EXPECT_EQ(hdr.report["gbuffer"]["targets"][3], "R16G16B16A16_SFLOAT");
    EXPECT_EQ(hdr.report["gbuffer"]["bitsPerPixel"], 192 + depth_extra);
}

TEST(DemoReport, HdrCountsThePostPass) {
    DemoOptions options = small_headless(true);
    const DemoRun forward = run_demo(options);
    EXPECT_EQ(forward.report["drawCalls"]["byPass"]["post"], 1);
    EXPECT_EQ(forward.report["drawCalls"]["total"], 9);
    options.path = PathChoice::Deferred;
    const DemoRun deferred = run_demo(options);
    EXPECT_EQ(deferred.report["path"], "deferred");
    EXPECT_EQ(deferred.report["drawCalls"]["byPass"]["post"], 1);
    EXPECT_FALSE(deferred.report["drawCalls"]["byPass"].contains("final")); // HDR: no encoding to decode
    EXPECT_EQ(deferred.report["drawCalls"]["total"], 11);
}

} // namespace
} // namespace game

namespace game {
namespace {

// The frame debugger's "render up to event" on the tutorial's Shadows scene (Unity's batching, so
// the G-buffer pass has one draw per batch): the last event is the whole frame, and a cut inside
// the G-buffer pass shows only what was drawn so far.
DemoRun shadows_until(int event, const char* view) {
    DemoOptions options = small_headless(false);
    options.scene = "shadows";
    options.path = PathChoice::Deferred;
    options.instancing = false;
    options.frames = 1;
    options.until_event = event;
    options.view = view;
    return run_demo(options);
}

// Pixels of the normal target (RT2 as stored) that an object's faces cover: neither the floor's
// up-facing normal (0.5, 1, 0.5) nor the cleared background.
std::size_t object_face_pixels(const engine::assets::RgbaImage& image) {
    std::size_t count = 0;
    for (std::size_t p = 0; p < image.pixels.size(); p += 4) {
        const int r = image.pixels[p], g = image.pixels[p + 1], b = image.pixels[p + 2];
        const bool background = r + g + b == 0;
        const bool floor = g > 250 && std::abs(r - 128) < 4 && std::abs(b - 128) < 4;
        count += !background && !floor;
    }
    return count;
}

TEST(FrameDebugger, TheLastEventIsTheWholeFrameAndGBufferEventsShowWhatIsDrawnSoFar) {
    DemoOptions whole_options = small_headless(false);
    whole_options.scene = "shadows";
    whole_options.path = PathChoice::Deferred;
    whole_options.instancing = false;
    whole_options.frames = 1;
    const DemoRun whole = run_demo(whole_options);
    const int events = whole.report["drawCalls"]["total"].get<int>();
    const int gbuffer_draws = whole.report["drawCalls"]["byPass"]["gbuffer"].get<int>();
    ASSERT_GT(gbuffer_draws, 10);

    const DemoRun last = shadows_until(events - 1, "shaded");
    EXPECT_EQ(last.image.pixels, whole.image.pixels) << "the last event's image is the full frame";
    EXPECT_EQ(last.report["drawCalls"]["total"].get<int>(), events);

    // The shadow maps' draws come first (the scene's lights cast soft shadows); then the floor is
    // the first G-buffer draw, and the objects come one batch at a time after it.
    const int shadow_draws = whole.report["drawCalls"]["byPass"].value("shadows", 0);
    EXPECT_GT(shadow_draws, 0);
    std::vector<std::size_t> faces;
    for (const int event : {1, gbuffer_draws / 2, gbuffer_draws - 1}) {
        const DemoRun cut = shadows_until(shadow_draws + event, "rt2");
        EXPECT_EQ(cut.validation_errors, 0u);
        EXPECT_EQ(cut.report["drawCalls"]["byPass"]["gbuffer"].get<int>(), event + 1);
        EXPECT_EQ(cut.report["drawCalls"]["byPass"]["lights"].get<int>(), 0) << "no light yet";
        faces.push_back(object_face_pixels(cut.image));
    }
    EXPECT_GT(faces[0], 0u);
    EXPECT_LT(faces[0], faces[1]) << "half the batches cover more than the first";
    EXPECT_LT(faces[1], faces[2]) << "and all of them more than half";
    EXPECT_EQ(last.validation_errors + whole.validation_errors, 0u);
}

// A cut inside a shadow map's pass shows that map, inside the screen-space shadows that texture:
// grey images (the stored values), with both near and far depths / lit and shadowed pixels.
TEST(FrameDebugger, ACutInAShadowPassShowsItsMap) {
    DemoOptions whole_options = small_headless(false);
    whole_options.scene = "shadows";
    whole_options.path = PathChoice::Deferred;
    whole_options.instancing = false; // as shadows_until plans it
    const DemoRun whole = run_demo(whole_options);
    int first_shadow = -1, first_screen = -1;
    const nlohmann::json& events = whole.report["events"];
    for (int i = 0; i < static_cast<int>(events.size()); ++i) {
        if (first_shadow < 0 && events[i]["pass"] == "shadows") first_shadow = i;
        if (first_screen < 0 && events[i]["pass"] == "screenShadows") first_screen = i;
    }
    ASSERT_GE(first_shadow, 0);
    ASSERT_GT(first_screen, first_shadow);
    for (const int event : {first_shadow, first_screen}) {
        const DemoRun cut = shadows_until(event, "shaded");
        EXPECT_EQ(cut.validation_errors, 0u);
        int darkest = 255, brightest = 0;
        bool grey = true;
        for (std::size_t p = 0; p < cut.image.pixels.size(); p += 4) {
            const int r = cut.image.pixels[p];
            grey = grey && r == cut.image.pixels[p + 1] && r == cut.image.pixels[p + 2];
            darkest = std::min(darkest, r);
            brightest = std::max(brightest, r);
        }
        EXPECT_TRUE(grey) << "event " << event;
        EXPECT_GT(brightest - darkest, 100) << "event " << event << ": a map with something in it";
    }
}

// Cached shadow maps through the whole demo: the spotlights scene with every light's shadows on.
// From the second frame on no spot map is drawn (the backend keeps them), and the picture is the
// first frame's, which drew them all.
TEST(ShadowMapCache, AStaticSpotSceneDrawsItsMapsOnceAndLooksTheSame) {
    DemoOptions options = engine::testing::headless_demo("spotlights", 2);
    options.path = PathChoice::Deferred;
    options.shadows = "on";
    options.frames = 1;
    const DemoRun once = run_demo(options);
    options.frames = 3;
    const DemoRun thrice = run_demo(options);
    const nlohmann::json& first = once.report["drawCalls"]["shadowPasses"];
    const nlohmann::json& last = thrice.report["drawCalls"]["shadowPasses"];
    ASSERT_EQ(first.size(), 10u) << "one map per spot light";
    EXPECT_EQ(once.report["shadowMaps"]["spot"]["layers"], 10) << "one spot array, a layer each";
    EXPECT_FALSE(once.report["shadowMaps"].contains("cascades"));
    ASSERT_EQ(last.size(), 10u);
    for (std::size_t i = 0; i < 10; ++i) {
        EXPECT_EQ(first[i]["update"], "first");
        EXPECT_TRUE(first[i]["drawn"].get<bool>());
        EXPECT_EQ(last[i]["update"], "unchanged");
        EXPECT_FALSE(last[i]["drawn"].get<bool>());
    }
    EXPECT_LT(thrice.report["drawCalls"]["total"].get<int>(), once.report["drawCalls"]["total"].get<int>());
    EXPECT_EQ(thrice.image.pixels, once.image.pixels) << "the kept maps shadow as the drawn ones did";
    EXPECT_EQ(once.validation_errors + thrice.validation_errors, 0u);
}

// Capture on demand through the demo: the Reflections scene's three baked probes are captured
// whole on the first frame and never again, until F5 (the panel's "capture all again") asks for
// them on frame 2: then all three again, six faces and a prefilter each, and the picture is the
// same (the scene did not change).
TEST(ProbeCapture, BakedProbesAreCapturedOnceAndAgainOnDemand) {
    DemoOptions options = engine::testing::headless_demo("reflections", 4);
    options.path = PathChoice::Deferred;
    const DemoRun plain = run_demo(options);
    options.script = "F5@2";
    const DemoRun again = run_demo(options);
    const nlohmann::json& first = plain.report["probeUpdates"];
    ASSERT_EQ(first.size(), 1u) << first.dump();
    EXPECT_EQ(first[0]["frame"], 0);
    EXPECT_EQ(first[0]["faces"], 18);
    EXPECT_EQ(first[0]["prefilters"], 3);
    const nlohmann::json& updates = again.report["probeUpdates"];
    ASSERT_EQ(updates.size(), 2u) << updates.dump();
    EXPECT_EQ(updates[1]["frame"], 2);
    EXPECT_EQ(updates[1]["faces"], 18);
    EXPECT_EQ(updates[1]["prefilters"], 3);
    EXPECT_EQ(again.image.pixels, plain.image.pixels);
    EXPECT_EQ(plain.validation_errors + again.validation_errors, 0u);
}

// Unity's time slicing through the demo: a realtime, every-frame probe sliced by face (from a
// scene file, as a user would set it) captures one face a frame and is prefiltered with every
// sixth; until its first prefilter it reflects the sky.
TEST(ProbeCapture, ARealtimeProbeSlicedByFaceCapturesOneFaceAFrame) {
    engine::assets::SceneAsset asset = build_builtin_scene("reflections-one-probe");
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
    DemoOptions options = engine::testing::headless_demo(path, 8);
    options.path = PathChoice::Deferred;
    const DemoRun run = run_demo(options);
    const nlohmann::json& updates = run.report["probeUpdates"];
    ASSERT_EQ(updates.size(), 8u) << updates.dump();
    for (int frame = 0; frame < 8; ++frame) {
        EXPECT_EQ(updates[frame]["frame"], frame);
        EXPECT_EQ(updates[frame]["faces"], 1) << "frame " << frame;
        EXPECT_EQ(updates[frame]["prefilters"], frame % 6 == 5 ? 1 : 0) << "frame " << frame;
    }
    EXPECT_EQ(run.validation_errors, 0u);
}

} // namespace
} // namespace game
