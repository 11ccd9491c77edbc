// The demo's feature settings with an injected declaration list (the backend's features declare
// none yet): --set's values and the panel's actions reach the view through apply(), the report
// writes each with its type, and the panel's section lists every setting. CPU only (ImGui without
// a renderer).
#include <gtest/gtest.h>

#include <imgui.h>

#include "demo_controls.hpp"
#include "demo_panel.hpp"
#include "engine/render/quality_tiers.hpp"
#include "engine/vulkan/backend.hpp"
#include "expect_error.hpp"
#include "frame_report.hpp"

namespace game {
namespace {

using engine::render::SettingDecl;
using engine::render::SettingType;

std::vector<SettingDecl> test_decls() {
    return {
        {"ssao.enabled", SettingType::Bool, 0, 1, {0, 1, 1}, "screen-space ambient occlusion"},
        {"ssao.radius", SettingType::Float, 0.05, 5, {0.3, 0.5, 0.5}, "the sampled hemisphere's radius"},
        {"ssao.samples", SettingType::Int, 4, 64, {8, 16, 32}, "samples per pixel"},
    };
}

DemoOptions options_with_decls() {
    DemoOptions options;
    options.setting_decls = test_decls();
    return options;
}

engine::render::ViewSettings resolve(const DemoSettings& settings, int tier) {
    engine::render::DeviceCaps caps;
    caps.device_class = engine::render::DeviceCaps::Class::Cpu;
    DemoSettings at_tier = settings;
    at_tier.tier = tier;
    return engine::render::resolve_view_settings(make_quality(at_tier, caps), engine::scene::Camera{},
                                                 make_overrides(at_tier), at_tier.setting_decls);
}

Action set_setting(const std::string& name, double value) {
    Action action{ActionKind::SetSetting, 0, name};
    action.number = value;
    return action;
}

TEST(DemoFeatureSettings, TheDeclarationsDefaultToTheBackendsFeatures) {
    const DemoSettings settings = settings_from(DemoOptions{});
    const std::span<const SettingDecl> declared = engine::vulkan::declared_settings();
    EXPECT_EQ(settings.setting_decls, std::vector<SettingDecl>(declared.begin(), declared.end()));
    EXPECT_EQ(settings_from(options_with_decls()).setting_decls, test_decls());
}

TEST(DemoFeatureSettings, SetValuesOverrideTheTierAndTheRestFollowIt) {
    DemoOptions options = options_with_decls();
    options.settings.set("ssao.radius", 2.0); // as --set ssao.radius=2 gives it
    const DemoSettings settings = settings_from(options);
    const engine::render::ViewSettings low = resolve(settings, 1);
    EXPECT_FLOAT_EQ(low.settings.get_float("ssao.radius"), 2.0f);
    EXPECT_EQ(low.settings.get_int("ssao.samples"), 8);
    EXPECT_FALSE(low.settings.get_bool("ssao.enabled"));
    const engine::render::ViewSettings high = resolve(settings, 3);
    EXPECT_FLOAT_EQ(high.settings.get_float("ssao.radius"), 2.0f);
    EXPECT_EQ(high.settings.get_int("ssao.samples"), 32);
}

TEST(DemoFeatureSettings, BadOptionsAreTheRunsError) {
    DemoOptions options = options_with_decls();
    options.settings.set("ssao.radius", 9);
    engine::testing::expect_error_containing([&] { settings_from(options); }, "ssao.radius=9");
    options.settings.clear();
    options.settings.set("decals.enabled", 1);
    engine::testing::expect_error_containing([&] { settings_from(options); }, "decals.enabled");
}

TEST(DemoFeatureSettings, ActionsSetAndResetSettingsAndBadOnesChangeNothing) {
    DemoSettings settings = settings_from(options_with_decls());
    EXPECT_EQ(apply(settings, set_setting("ssao.samples", 12), {}).summary, "setting ssao.samples=12");
    EXPECT_EQ(apply(settings, set_setting("ssao.enabled", 0), {}).summary, "setting ssao.enabled=false");
    EXPECT_EQ(make_overrides(settings).settings.get_int("ssao.samples"), 12);
    EXPECT_EQ(resolve(settings, 3).settings.get_int("ssao.samples"), 12);
    EXPECT_FALSE(resolve(settings, 3).settings.get_bool("ssao.enabled"));

    const engine::render::SettingValues before = settings.feature_settings;
    engine::testing::expect_error_containing([&] { apply(settings, set_setting("ssao.samples", 65), {}); },
                                             "ssao.samples=65: out of range, 4 to 64");
    engine::testing::expect_error_containing([&] { apply(settings, set_setting("ssao.samples", 6.5), {}); },
                                             "not an integer");
    engine::testing::expect_error_containing([&] { apply(settings, set_setting("ssao.enabled", 2), {}); },
                                             "not a bool");
    engine::testing::expect_error_containing([&] { apply(settings, set_setting("ssao.radios", 1), {}); },
                                             "'ssao.radios'");
    EXPECT_EQ(settings.feature_settings, before);

    EXPECT_EQ(apply(settings, {ActionKind::ResetSetting, 0, "ssao.samples"}, {}).summary,
              "setting ssao.samples the tier's");
    EXPECT_EQ(resolve(settings, 3).settings.get_int("ssao.samples"), 32);
    EXPECT_TRUE(settings.feature_settings.has("ssao.enabled"));
    apply(settings, {ActionKind::ResetSetting}, {}); // every one
    EXPECT_TRUE(settings.feature_settings.empty());
    engine::testing::expect_error_containing(
        [&] {
            apply(settings, {ActionKind::ResetSetting, 0, "x.y"}, {});
        },
        "'x.y'");
}

TEST(DemoFeatureSettings, TheReportWritesEachSettingWithItsType) {
    const std::vector<SettingDecl> decls = test_decls();
    engine::render::FramePlan plan;
    plan.settings = engine::render::resolve_settings(decls, 2, {});
    ReportContext context;
    context.setting_decls = decls;
    const nlohmann::json report = make_frame_report(plan, context);
    const nlohmann::json& settings = report.at("settings");
    ASSERT_TRUE(settings.is_object());
    EXPECT_EQ(settings.size(), 3u);
    EXPECT_TRUE(settings.at("ssao.enabled").is_boolean());
    EXPECT_EQ(settings.at("ssao.enabled"), true);
    EXPECT_TRUE(settings.at("ssao.samples").is_number_integer());
    EXPECT_EQ(settings.at("ssao.samples"), 16);
    EXPECT_TRUE(settings.at("ssao.radius").is_number_float());
    EXPECT_DOUBLE_EQ(settings.at("ssao.radius").get<double>(), 0.5);
    EXPECT_TRUE(make_frame_report(engine::render::FramePlan{}, ReportContext{}).at("settings").empty());
}

TEST(DemoFeatureSettings, ThePanelShowsTheFramesValueAndItsEditsAreClampedActions) {
    DemoSettings settings = settings_from(options_with_decls());
    const std::vector<SettingDecl> decls = test_decls();
    engine::render::FramePlan plan;
    PanelFrame frame;
    frame.settings = &settings;
    frame.plan = &plan;
    frame.active_tier = 1;
    EXPECT_EQ(shown_setting_value(frame, decls[2]), 8.0); // no resolved value yet: the tier's default
    apply(settings, set_setting("ssao.samples", 20), {});
    EXPECT_EQ(shown_setting_value(frame, decls[2]), 20.0); // what the user chose
    plan.settings.set("ssao.samples", 24);
    EXPECT_EQ(shown_setting_value(frame, decls[2]), 24.0); // what the frame used

    const Action radius = setting_action(decls[1], 5.0000001); // a float slider's top end
    EXPECT_EQ(radius.kind, ActionKind::SetSetting);
    EXPECT_EQ(radius.text, "ssao.radius");
    EXPECT_EQ(radius.number, 5.0);
    EXPECT_EQ(setting_action(decls[1], 0.0).number, 0.05);
    EXPECT_EQ(setting_action(decls[2], 11.6).number, 12.0);
    EXPECT_NO_THROW(apply(settings, setting_action(decls[1], 0.049999f), {}));
}

TEST(DemoFeatureSettings, ThePanelSectionDrawsEverySettingWithoutARenderer) {
    DemoSettings settings = settings_from(options_with_decls());
    apply(settings, set_setting("ssao.radius", 1.0), {});
    engine::render::FramePlan plan;
    plan.settings = engine::render::resolve_settings(settings.setting_decls, 2, settings.feature_settings);
    PanelFrame frame;
    frame.settings = &settings;
    frame.plan = &plan;
    frame.active_tier = 2;

    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 600);
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    std::vector<Action> actions;
    float drawn_height = 0.0f, row = 0.0f;
    for (int f = 0; f < 2; ++f) {
        ImGui::NewFrame();
        ImGui::Begin("Demo");
        ImGui::SetNextItemOpen(true);
        const float top = ImGui::GetCursorPosY();
        feature_settings_section(frame, actions);
        drawn_height = ImGui::GetCursorPosY() - top;
        row = ImGui::GetFrameHeight();
        ImGui::End();
        ImGui::Render();
    }
    ImGui::DestroyContext();
    // The header and a row per setting (a widget, the overridden one's "tier's" beside it).
    EXPECT_GE(drawn_height, row * static_cast<float>(1 + settings.setting_decls.size()));
    EXPECT_TRUE(actions.empty()); // nothing was clicked
}

} // namespace
} // namespace game
