// The engine's render harness (tests/support/render_harness.hpp), with which the engine's render
// tests render the built-in scenes instead of the demo, against the demo's own run loop: the same
// scene and settings give the same pixels, bit for bit, and the same frame-debugger events, so
// the goldens the engine's tests hold are the demo's pictures. Among the cases are the scenes the
// tests make themselves (tests/support/test_scenes.hpp: peer, the Reflections scene's probe states,
// empty), a scene file without a camera, probes, cached shadow maps and a tier's own settings.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "demo_app.hpp"
#include "golden_image.hpp"
#include "headless_demo.hpp"
#include "render_harness.hpp"

namespace game {
namespace {

struct Case {
    const char* scene;
    PathChoice path;
    bool hdr;
    const char* shadows = "scene";
    bool no_support = false; // deferred reflections "no support": the R key on the first frame
    int tier = 0;
};

std::string case_name(const Case& c) {
    std::string name = c.scene;
    for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    name += c.path == PathChoice::Forward ? "_forward" : c.path == PathChoice::Deferred ? "_deferred" : "_tier";
    if (c.tier) name += std::to_string(c.tier);
    return name + (std::string(c.shadows) == "on" ? "_shadows" : "") + (c.no_support ? "_nosupport" : "") +
           (c.hdr ? "_hdr" : "_ldr");
}

class HarnessMatchesTheDemo : public ::testing::TestWithParam<Case> {};

TEST_P(HarnessMatchesTheDemo, SamePixelsAndEvents) {
    const Case c = GetParam();
    const std::string scene =
        std::string(c.scene).ends_with(".gltf") ? engine::testing::model_path(c.scene) : std::string(c.scene);
    DemoOptions options = engine::testing::headless_demo(scene, 3);
    options.path = c.path;
    if (c.tier == 0) options.hdr = c.hdr;
    options.shadows = c.shadows;
    options.pixel_lights = 64;
    options.tier = c.tier;
    if (c.no_support) options.script = "R@0";
    const DemoRun demo = run_demo(options);

    engine::testing::RenderSettings settings;
    settings.frames = 3;
    if (c.path == PathChoice::Forward) settings.path = engine::render::RenderingPath::Forward;
    if (c.path == PathChoice::Deferred) settings.path = engine::render::RenderingPath::Deferred;
    if (c.tier == 0) settings.hdr = c.hdr;
    settings.shadows = *engine::render::shadow_switch_from_name(c.shadows);
    settings.pixel_lights = 64;
    settings.tier = c.tier;
    if (c.no_support) settings.reflections = engine::render::DeferredReflections::NoSupport;
    const engine::testing::RenderRun run = engine::testing::render_scene(scene, settings);

    EXPECT_EQ(demo.validation_errors + run.validation_errors, 0u);
    EXPECT_EQ(demo.report["tier"], run.tier);
    EXPECT_EQ(demo.report["path"], engine::render::path_name(run.plan.path));
    ASSERT_EQ(demo.image.width, run.image.width);
    ASSERT_EQ(demo.image.height, run.image.height);
    EXPECT_TRUE(demo.image.pixels == run.image.pixels) << "the harness renders another picture than the demo";
    const std::vector<engine::testing::FrameEvent> events = engine::testing::frame_events(run.plan);
    ASSERT_EQ(demo.report["events"].size(), events.size());
    for (std::size_t i = 0; i < events.size(); ++i) {
        const nlohmann::json& e = demo.report["events"][i];
        SCOPED_TRACE("event " + std::to_string(i));
        EXPECT_EQ(e["pass"], engine::render::pass_name(events[i].pass));
        EXPECT_EQ(e["view"], events[i].view);
        EXPECT_EQ(e["meshId"], events[i].mesh);
        EXPECT_EQ(e["material"], events[i].material);
        if (events[i].light == engine::render::kNoLight) {
            EXPECT_TRUE(e["light"].is_null());
        } else {
            EXPECT_EQ(e["light"], events[i].light);
        }
        EXPECT_EQ(e["instances"], events[i].instances);
        EXPECT_EQ(e["batchedObjects"], events[i].batched_objects);
        EXPECT_EQ(e["breakReason"], engine::render::break_reason_name(events[i].break_reason));
    }
    const nlohmann::json& probe_updates = demo.report["probeUpdates"];
    ASSERT_EQ(probe_updates.size(), run.probe_updates.size());
    for (std::size_t i = 0; i < run.probe_updates.size(); ++i) {
        EXPECT_EQ(probe_updates[i]["frame"], run.probe_updates[i].frame);
        EXPECT_EQ(probe_updates[i]["faces"], run.probe_updates[i].faces);
        EXPECT_EQ(probe_updates[i]["prefilters"], run.probe_updates[i].prefilters);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, HarnessMatchesTheDemo,
                         ::testing::Values(Case{"demo", PathChoice::Deferred, false},
                                           Case{"demo", PathChoice::UseTier, false, "scene", false, 3},
                                           Case{"spotlights", PathChoice::Deferred, false, "on"},
                                           Case{"mixed", PathChoice::Forward, true, "on"},
                                           Case{"reflections", PathChoice::Deferred, false, "scene", true},
                                           Case{"peer", PathChoice::Deferred, false},
                                           Case{"reflections-inside-sharp", PathChoice::Deferred, false},
                                           Case{"reflections-middle-short", PathChoice::Forward, false},
                                           Case{"reflections-one-probe", PathChoice::Deferred, true},
                                           Case{"empty", PathChoice::Deferred, true},
                                           Case{"Box/glTF/Box.gltf", PathChoice::Deferred, false}),
                         [](const auto& info) { return case_name(info.param); });

} // namespace
} // namespace game
