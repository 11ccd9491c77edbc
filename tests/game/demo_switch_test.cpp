// Switching scenes and settings mid-run (headless, lavapipe, validation on), through the handler
// keys and the panel use: the new world's meshes and textures replace the old ones on the GPU, and
// the frame after the switch is exactly what a fresh run of that scene renders.
#include <gtest/gtest.h>

#include <cstdlib>

#include "demo_app.hpp"
#include "headless_demo.hpp"

namespace game {
namespace {

DemoOptions headless(const std::string& scene, int frames) {
    DemoOptions options = engine::testing::headless_demo(scene, frames);
    options.path = PathChoice::Deferred;
    return options;
}

TEST(DemoSwitch, ASceneSwitchRendersLikeAFreshRunOfThatScene) {
    // reflections has textures and other meshes than demo: stale GPU meshes would show.
    const DemoRun switched = run_demo(headless("demo", 3), {{1, {ActionKind::SetScene, 0, "reflections"}}});
    const DemoRun fresh = run_demo(headless("reflections", 1));
    EXPECT_EQ(switched.validation_errors, 0u);
    EXPECT_EQ(switched.report["scene"], "reflections");
    ASSERT_EQ(switched.image.pixels.size(), fresh.image.pixels.size());
    EXPECT_TRUE(switched.image.pixels == fresh.image.pixels);
}

TEST(DemoSwitch, LightCountReloadsManyLights) {
    const DemoRun run = run_demo(headless("manylights", 2), {{1, {ActionKind::SetLights, 5}}});
    EXPECT_EQ(run.validation_errors, 0u);
    EXPECT_EQ(run.report["stats"]["lights"]["point"], 5);
}

TEST(DemoSwitch, AFileThatDoesNotLoadIsReportedAndTheRunGoesOn) {
    const DemoRun run = run_demo(headless("demo", 3), {{1, {ActionKind::SetScene, 0, "/nonexistent/scene.gltf"}},
                                                       {2, {ActionKind::SetTier, 4}}});
    EXPECT_EQ(run.validation_errors, 0u);
    EXPECT_EQ(run.report["scene"], "demo");
    const nlohmann::json& actions = run.report["actions"];
    ASSERT_EQ(actions.size(), 2u);
    EXPECT_NE(actions[0]["error"].get<std::string>().find("/nonexistent/scene.gltf"), std::string::npos);
    EXPECT_NE(actions[1]["error"].get<std::string>().find("tier 4"), std::string::npos);
    EXPECT_FALSE(run.image.pixels.empty());
}

TEST(DemoSwitch, TargetViewsShowEachGBufferTarget) {
    // The frame debugger's RT views: each target's colour differs from the shaded image and from
    // the other targets, and its alpha from its colour.
    const auto render_view = [](engine::render::DebugView view) {
        const DemoRun run = run_demo(headless("demo", 1), {{0, {ActionKind::SetView, static_cast<int>(view)}}});
        EXPECT_EQ(run.validation_errors, 0u);
        EXPECT_EQ(run.report["view"], std::string(engine::render::debug_view_name(view)));
        return run.image.pixels;
    };
    std::vector<std::vector<std::uint8_t>> colours = {run_demo(headless("demo", 1)).image.pixels};
    for (int target = 0; target < 4; ++target) {
        const std::vector<std::uint8_t> colour = render_view(engine::render::gbuffer_target_view(target, false));
        const std::vector<std::uint8_t> alpha = render_view(engine::render::gbuffer_target_view(target, true));
        for (const auto& earlier : colours) EXPECT_FALSE(colour == earlier) << "RT" << target;
        EXPECT_FALSE(alpha == colour) << "RT" << target;
        colours.push_back(colour);
    }
}

TEST(DemoSwitch, FeatureSettingsReachThePlanAndTheReport) {
    // A declaration list of the demo's own, names no feature reads (the backend's ambient
    // occlusion reads its ssao.* ones): a --set value and a panel action at frame 1 reach the last
    // frame's plan, the rest is the tier's.
    DemoOptions options = headless("demo", 2);
    options.tier = 2;
    options.setting_decls = std::vector<engine::render::SettingDecl>{
        {"example.enabled", engine::render::SettingType::Bool, 0, 1, {0, 1, 1}, ""},
        {"example.radius", engine::render::SettingType::Float, 0.05, 5, {0.3, 0.5, 0.5}, ""},
        {"example.samples", engine::render::SettingType::Int, 4, 64, {8, 16, 32}, ""},
    };
    options.settings.set("example.radius", 1.25);
    Action samples{ActionKind::SetSetting, 0, "example.samples"};
    samples.number = 40;
    const DemoRun run = run_demo(options, {{1, samples}});
    EXPECT_EQ(run.validation_errors, 0u);
    const nlohmann::json& settings = run.report["settings"];
    EXPECT_EQ(settings, nlohmann::json({{"example.enabled", true}, {"example.radius", 1.25}, {"example.samples", 40}}));
    const nlohmann::json& actions = run.report["actions"];
    ASSERT_EQ(actions.size(), 1u);
    EXPECT_EQ(actions[0]["action"], "setting example.samples=40");
}

} // namespace
} // namespace game
