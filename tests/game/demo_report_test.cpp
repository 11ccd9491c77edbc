// The demo's own frame report and its frame debugger, headless on lavapipe through the demo's run
// loop with validation on: the fields tools read, the draw counts per pass the report states, and
// "render up to event" as the demo's --until-event drives it. (The engine's own render tests, the
// goldens of the demo scene among them, are under tests/render and link no game library.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "demo_app.hpp"
#include "headless_demo.hpp"

namespace game {
namespace {

// The forward path, the demo scene, two frames at 160x90.
DemoOptions small_headless(bool hdr) {
    DemoOptions options = engine::testing::headless_demo("demo", 2);
    options.path = PathChoice::Forward;
    options.hdr = hdr;
    return options;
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
    // The device's identity, as tools/dev gpu-check prints it: the type by name, a driver, a version.
    const std::set<std::string> types{"discrete", "integrated", "virtual", "cpu", "other"};
    EXPECT_TRUE(types.contains(r["deviceType"].get<std::string>())) << r["deviceType"];
    EXPECT_FALSE(r["deviceDriver"].get<std::string>().empty());
    EXPECT_TRUE(std::regex_match(r["deviceVulkanVersion"].get<std::string>(), std::regex("1\\.[0-9]+\\.[0-9]+")))
        << r["deviceVulkanVersion"];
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
    // Tier 2 fuses the deferred full-screen work: the same 7 batches fill the G-buffer, then one
    // composite (the final pass's draw) reflects the sky, adds the directional light and decodes
    // RT3; then the sky.
    EXPECT_EQ(r["deferredPasses"], "fused");
    EXPECT_EQ(r["drawCalls"]["byPass"]["gbuffer"], 7);
    EXPECT_EQ(r["drawCalls"]["byPass"]["final"], 1);
    EXPECT_FALSE(r["drawCalls"]["byPass"].contains("reflections"));
    EXPECT_FALSE(r["drawCalls"]["byPass"].contains("lights"));
    EXPECT_EQ(r["drawCalls"]["byPass"]["skybox"], 1);
    EXPECT_EQ(r["drawCalls"]["total"], 9);
    // Unity's layout, as the seed's draw-call table counts it: one reflection draw (the sky, no
    // probes), one directional light, the LDR final pass and the sky.
    options.deferred_passes = "unity";
    const nlohmann::json unity = run_demo(options).report;
    options.deferred_passes = "tier";
    EXPECT_EQ(unity["deferredPasses"], "unity");
    EXPECT_EQ(unity["drawCalls"]["byPass"]["gbuffer"], 7);
    EXPECT_EQ(unity["drawCalls"]["byPass"]["reflections"], 1);
    EXPECT_EQ(unity["drawCalls"]["byPass"]["lights"], 1);
    EXPECT_EQ(unity["drawCalls"]["byPass"]["final"], 1);
    EXPECT_EQ(unity["drawCalls"]["byPass"]["skybox"], 1);
    EXPECT_EQ(unity["drawCalls"]["total"], 11);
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
    // Fused (tier 2): the sky's reflection is the composite's, which is the light's draw.
    EXPECT_EQ(deferred.report["drawCalls"]["total"], 10);
    options.deferred_passes = "unity";
    EXPECT_EQ(run_demo(options).report["drawCalls"]["total"], 11);
}

// The frame debugger's "render up to event" on the tutorial's Shadows scene (Unity's batching, so
// the G-buffer pass has one draw per batch): the last event is the whole frame, and a cut inside
// the G-buffer pass shows only what was drawn so far.
DemoRun shadows_until(int event, const char* view, int tier = 0) {
    DemoOptions options = small_headless(false);
    options.tier = tier;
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

// A cut inside a shadow map's pass shows that map, inside the screen-space shadows (tier 3) that
// texture: grey images (the stored values), with both near and far depths / lit and shadowed
// pixels. Tier 2 has no screen-space pass: its events are the maps' and the lighting's.
class FrameDebuggerTiers : public ::testing::TestWithParam<int> {};

TEST_P(FrameDebuggerTiers, ACutInAShadowPassShowsItsMap) {
    const int tier = GetParam();
    DemoOptions whole_options = small_headless(false);
    whole_options.tier = tier;
    whole_options.scene = "shadows";
    whole_options.path = PathChoice::Deferred;
    whole_options.instancing = false; // as shadows_until plans it
    const DemoRun whole = run_demo(whole_options);
    EXPECT_EQ(whole.report["screenSpaceShadows"], tier == 3);
    int first_shadow = -1, first_screen = -1;
    const nlohmann::json& events = whole.report["events"];
    for (int i = 0; i < static_cast<int>(events.size()); ++i) {
        if (first_shadow < 0 && events[i]["pass"] == "shadows") first_shadow = i;
        if (first_screen < 0 && events[i]["pass"] == "screenShadows") first_screen = i;
    }
    ASSERT_GE(first_shadow, 0);
    std::vector<int> cuts = {first_shadow};
    if (tier == 3) {
        ASSERT_GT(first_screen, first_shadow);
        cuts.push_back(first_screen);
    } else {
        EXPECT_LT(first_screen, 0) << "no screen-space shadows below tier 3";
    }
    for (const int event : cuts) {
        const DemoRun cut = shadows_until(event, "shaded", tier);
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

INSTANTIATE_TEST_SUITE_P(Tiers, FrameDebuggerTiers, ::testing::Values(2, 3),
                         [](const auto& info) { return "tier" + std::to_string(info.param); });

} // namespace
} // namespace game
