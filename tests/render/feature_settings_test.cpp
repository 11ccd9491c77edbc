// Features' declared settings: resolved per tier, overridden, and refused with a message that names
// the setting, the value and the range; --set's parsing; the view and the plan carry them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/render/feature_settings.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/quality_tiers.hpp"
#include "planner_world.hpp"

namespace engine::render {
namespace {

// A test-only declaration list shaped like the next features' (SSAO, decals).
std::vector<SettingDecl> test_decls() {
    return {
        {"ssao.enabled", SettingType::Bool, 0, 1, {0, 1, 1}, "screen-space ambient occlusion"},
        {"ssao.radius", SettingType::Float, 0.05, 5, {0.3, 0.5, 0.5}, "the sampled hemisphere's radius, metres"},
        {"ssao.samples", SettingType::Int, 4, 64, {8, 16, 32}, "samples per pixel"},
        {"decals.enabled", SettingType::Bool, 0, 1, {1, 1, 1}, ""},
    };
}

std::string error_of(const auto& action) {
    try {
        action();
    } catch (const Error& error) {
        return error.what();
    }
    ADD_FAILURE() << "expected an engine::Error";
    return {};
}

TEST(FeatureSettings, EachSettingTakesItsTiersDefaultInDeclarationOrder) {
    const std::vector<SettingDecl> decls = test_decls();
    for (int tier = 1; tier <= 3; ++tier) {
        const SettingValues values = resolve_settings(decls, tier, {});
        ASSERT_EQ(values.size(), decls.size());
        std::size_t i = 0;
        for (const SettingValues::Entry& entry : values) {
            EXPECT_EQ(entry.name, decls[i].name);
            EXPECT_EQ(entry.value, decls[i].tier_default[static_cast<std::size_t>(tier - 1)]);
            ++i;
        }
    }
    const SettingValues low = resolve_settings(decls, 1, {});
    EXPECT_FALSE(low.get_bool("ssao.enabled"));
    EXPECT_FLOAT_EQ(low.get_float("ssao.radius"), 0.3f);
    EXPECT_EQ(low.get_int("ssao.samples"), 8);
    const SettingValues high = resolve_settings(decls, 3, {});
    EXPECT_TRUE(high.get_bool("ssao.enabled"));
    EXPECT_EQ(high.get_int("ssao.samples"), 32);
    EXPECT_TRUE(resolve_settings({}, 2, {}).empty());
}

TEST(FeatureSettings, OverridesWinOverTheTierAndKeepTheDeclarationOrder) {
    SettingValues overrides;
    overrides.set("ssao.samples", 64);
    overrides.set("ssao.enabled", 0);
    const SettingValues values = resolve_settings(test_decls(), 3, overrides);
    EXPECT_EQ(values.get_int("ssao.samples"), 64);
    EXPECT_FALSE(values.get_bool("ssao.enabled"));
    EXPECT_FLOAT_EQ(values.get_float("ssao.radius"), 0.5f);
    EXPECT_EQ(values.begin()->name, "ssao.enabled");
    // The ends of a range are in it.
    overrides.set("ssao.samples", 4);
    overrides.set("ssao.radius", 5);
    EXPECT_EQ(resolve_settings(test_decls(), 1, overrides).get_float("ssao.radius"), 5.0f);
}

TEST(FeatureSettings, ValuesSetEraseAndCompare) {
    SettingValues a;
    a.set("x.a", 1);
    a.set("x.b", 2);
    a.set("x.a", 3); // replaced in place
    EXPECT_EQ(a.size(), 2u);
    EXPECT_EQ(a.begin()->name, "x.a");
    EXPECT_EQ(a.get("x.a"), 3.0);
    SettingValues b;
    b.set("x.a", 3);
    b.set("x.b", 2);
    EXPECT_EQ(a, b);
    EXPECT_TRUE(b.erase("x.b"));
    EXPECT_FALSE(b.erase("x.b"));
    EXPECT_NE(a, b);
    EXPECT_FALSE(b.has("x.b"));
    EXPECT_EQ(b.find("x.b"), std::nullopt);
}

TEST(FeatureSettings, ReadingASettingNoOneDeclaredNamesIt) {
    const SettingValues values = resolve_settings(test_decls(), 2, {});
    const std::string message = error_of([&] { (void)values.get_float("ssao.radiu"); });
    EXPECT_NE(message.find("ssao.radiu"), std::string::npos) << message;
    EXPECT_NE(message.find("ssao.radius"), std::string::npos) << message; // what the set holds
    EXPECT_THROW((void)SettingValues{}.get_bool("decals.enabled"), Error);
    EXPECT_THROW((void)SettingValues{}.get_int("ssao.samples"), Error);
}

TEST(FeatureSettings, ABadOverrideNamesTheSettingTheValueAndTheRange) {
    const auto resolve_with = [](const std::string& name, double value) {
        SettingValues overrides;
        overrides.set(name, value);
        return error_of([&] { resolve_settings(test_decls(), 2, overrides); });
    };
    const std::string range = resolve_with("ssao.radius", 9);
    EXPECT_NE(range.find("ssao.radius=9"), std::string::npos) << range;
    EXPECT_NE(range.find("0.05 to 5"), std::string::npos) << range;
    const std::string below = resolve_with("ssao.samples", 2);
    EXPECT_NE(below.find("ssao.samples=2"), std::string::npos) << below;
    EXPECT_NE(below.find("4 to 64"), std::string::npos) << below;
    const std::string fraction = resolve_with("ssao.samples", 8.5);
    EXPECT_NE(fraction.find("not an integer"), std::string::npos) << fraction;
    const std::string not_bool = resolve_with("ssao.enabled", 0.5);
    EXPECT_NE(not_bool.find("ssao.enabled=0.5"), std::string::npos) << not_bool;
    EXPECT_NE(not_bool.find("not a bool"), std::string::npos) << not_bool;
    const std::string unknown = resolve_with("ssao.radios", 1);
    EXPECT_NE(unknown.find("ssao.radios"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("ssao.radius"), std::string::npos) << unknown; // the known ones listed
    // With no declarations at all, every override is unknown.
    SettingValues overrides;
    overrides.set("ssao.radius", 1);
    const std::string none = error_of([&] { resolve_settings({}, 2, overrides); });
    EXPECT_NE(none.find("no feature declares any setting"), std::string::npos) << none;
}

TEST(FeatureSettings, BadDeclarationsAreRefused) {
    const auto refused = [](std::vector<SettingDecl> decls, const std::string& fragment) {
        const std::string message = error_of([&] { check_setting_decls(decls); });
        EXPECT_NE(message.find(fragment), std::string::npos) << message;
    };
    std::vector<SettingDecl> decls = test_decls();
    EXPECT_NO_THROW(check_setting_decls(decls));
    decls.push_back(decls[1]);
    refused(decls, "declared twice");
    refused({{"radius", SettingType::Float, 0, 1, {0, 0, 0}, ""}}, "feature.setting");
    refused({{"ssao.", SettingType::Float, 0, 1, {0, 0, 0}, ""}}, "feature.setting");
    refused({{"a.b", SettingType::Float, 2, 1, {1, 1, 1}, ""}}, "above max");
    refused({{"a.b", SettingType::Bool, 0, 2, {1, 1, 1}, ""}}, "0 to 1");
    refused({{"a.b", SettingType::Int, 0, 8, {1, 2.5, 3}, ""}}, "tier 2's default 2.5");
    refused({{"a.b", SettingType::Float, 0, 1, {0, 0, 7}, ""}}, "tier 3's default 7");
    EXPECT_THROW(test_decls()[0].default_for(4), Error);
}

TEST(FeatureSettings, AssignmentsParseEachType) {
    const std::vector<SettingDecl> decls = test_decls();
    const SettingAssignment radius = parse_setting_assignment("ssao.radius=0.25", decls);
    EXPECT_EQ(radius.name, "ssao.radius");
    EXPECT_DOUBLE_EQ(radius.value, 0.25);
    EXPECT_EQ(parse_setting_assignment("ssao.radius=2", decls).value, 2.0);
    EXPECT_EQ(parse_setting_assignment("ssao.samples=12", decls).value, 12.0);
    for (const char* on : {"true", "on", "1"})
        EXPECT_EQ(parse_setting_assignment(std::string("ssao.enabled=") + on, decls).value, 1.0);
    for (const char* off : {"false", "off", "0"}) {
        EXPECT_EQ(parse_setting_assignment(std::string("decals.enabled=") + off, decls).value, 0.0);
    }
}

TEST(FeatureSettings, BadAssignmentsSayWhat) {
    const std::vector<SettingDecl> decls = test_decls();
    const auto message = [&](const std::string& text) {
        return error_of([&] { parse_setting_assignment(text, decls); });
    };
    const std::string no_equals = message("ssao.radius");
    EXPECT_NE(no_equals.find("--set ssao.radius"), std::string::npos) << no_equals;
    EXPECT_NE(no_equals.find("NAME=VALUE"), std::string::npos) << no_equals;
    const std::string unknown = message("ssao.radios=1");
    EXPECT_NE(unknown.find("'ssao.radios'"), std::string::npos) << unknown;
    for (const SettingDecl& decl : decls) EXPECT_NE(unknown.find(decl.name), std::string::npos) << unknown;
    const std::string range = message("ssao.radius=9");
    EXPECT_NE(range.find("--set ssao.radius=9: "), std::string::npos) << range;
    EXPECT_NE(range.find("0.05 to 5"), std::string::npos) << range;
    EXPECT_NE(message("ssao.radius=big").find("expected a number"), std::string::npos);
    EXPECT_NE(message("ssao.radius=").find("expected a number"), std::string::npos);
    EXPECT_NE(message("ssao.radius=nan").find("expected a number"), std::string::npos);
    EXPECT_NE(message("ssao.radius=0.5x").find("expected a number"), std::string::npos);
    EXPECT_NE(message("ssao.samples=8.5").find("not an integer"), std::string::npos);
    EXPECT_NE(message("ssao.samples=many").find("4 to 64"), std::string::npos);
    EXPECT_NE(message("ssao.enabled=yes").find("true, false, on, off"), std::string::npos);
    const std::string none = error_of([] { parse_setting_assignment("ssao.radius=1", {}); });
    EXPECT_NE(none.find("no feature declares any setting"), std::string::npos) << none;
}

TEST(FeatureSettings, ValuesAndDeclarationsAreWrittenAsTheUserWritesThem) {
    const std::vector<SettingDecl> decls = test_decls();
    EXPECT_EQ(format_setting_value(decls[0], 1), "true");
    EXPECT_EQ(format_setting_value(decls[1], 0.05), "0.05");
    EXPECT_EQ(format_setting_value(decls[2], 16), "16");
    EXPECT_EQ(describe_setting(decls[1]),
              "ssao.radius (float, 0.05 to 5; tiers 0.3 / 0.5 / 0.5): the sampled hemisphere's radius, metres");
    EXPECT_EQ(describe_setting(decls[3]), "decals.enabled (bool, true or false; tiers true / true / true)");
}

TEST(FeatureSettings, TheViewResolvesThemAtTheActiveTierAndThePlanCarriesThem) {
    const std::vector<SettingDecl> decls = test_decls();
    QualitySettings quality({.device_class = DeviceCaps::Class::Cpu});
    quality.emulate(1);
    const scene::Camera camera;
    ViewOverrides overrides;
    overrides.settings.set("ssao.radius", 1.5);
    const ViewSettings view = resolve_view_settings(quality, camera, overrides, decls);
    EXPECT_EQ(view.settings.get_int("ssao.samples"), 8); // tier 1's
    EXPECT_FLOAT_EQ(view.settings.get_float("ssao.radius"), 1.5f);
    // Existing callers declare nothing and resolve nothing.
    EXPECT_TRUE(resolve_view_settings(quality, camera).settings.empty());
    EXPECT_THROW(resolve_view_settings(quality, camera, overrides), Error); // an override nobody declares

    PlannerWorld world;
    world.add_object(glm::vec3(0.0f));
    scene::update_world_transforms(world.registry);
    PlanRequest request;
    request.camera = world.camera;
    request.view = view;
    const FramePlan plan = plan_frame(world.registry, world.materials, world.meshes, request);
    EXPECT_EQ(plan.settings, view.settings);
    EXPECT_TRUE(world.plan(RenderingPath::Forward).settings.empty());
    // A capture keeps the camera's feature settings.
    EXPECT_EQ(capture_view_settings(view).settings, view.settings);
}

} // namespace
} // namespace engine::render
