// The editor through the demo's own run loop (--edit scripts, headless, validation on): a light's
// range moves its lit footprint where geometry says, undo and save give back the same plan and the
// same bits, and picking selects what the pixel shows in both paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "builtin_scenes.hpp"
#include "demo_app.hpp"
#include "headless_demo.hpp"

namespace {

using engine::render::FramePlan;
using nlohmann::json;

const std::filesystem::path kOut = std::filesystem::path(ENGINE_TEST_OUTPUT_DIR) / "editor";

game::DemoRun run_with_edits(game::DemoOptions options, const json& script, const std::string& name) {
    std::filesystem::create_directories(kOut);
    if (!script.is_null()) {
        const std::filesystem::path path = kOut / (name + ".json");
        std::ofstream(path) << script.dump(1);
        options.edit = path.string();
    }
    options.screenshot = (kOut / (name + ".png")).string();
    return game::run_demo(options);
}

game::DemoOptions small(const std::string& scene, const std::string& path, int frames) {
    game::DemoOptions options = engine::testing::headless_demo(scene, frames);
    options.width = 320;
    options.height = 180;
    options.path = path == "forward" ? game::PathChoice::Forward : game::PathChoice::Deferred;
    return options;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// The plans agree in what the GPU reads (constants, objects, instances, materials, lights) and in
// every pass's draws, in order.
void expect_same_plan(const FramePlan& a, const FramePlan& b) {
    EXPECT_EQ(std::memcmp(&a.constants, &b.constants, sizeof(a.constants)), 0);
    ASSERT_EQ(a.views.size(), b.views.size());
    for (std::size_t v = 0; v < a.views.size(); ++v) {
        EXPECT_EQ(std::memcmp(&a.views[v].constants, &b.views[v].constants, sizeof(a.views[v].constants)), 0) << v;
    }
    EXPECT_TRUE(same_bytes(a.objects, b.objects));
    EXPECT_TRUE(same_bytes(a.instances, b.instances));
    EXPECT_TRUE(same_bytes(a.materials, b.materials));
    EXPECT_TRUE(same_bytes(a.lights, b.lights));
    ASSERT_EQ(a.passes.size(), b.passes.size());
    for (std::size_t p = 0; p < a.passes.size(); ++p) {
        EXPECT_EQ(a.passes[p].id, b.passes[p].id);
        ASSERT_EQ(a.passes[p].draws.size(), b.passes[p].draws.size()) << p;
        for (std::size_t d = 0; d < a.passes[p].draws.size(); ++d) {
            const auto& x = a.passes[p].draws[d];
            const auto& y = b.passes[p].draws[d];
            EXPECT_TRUE(x.mesh == y.mesh && x.material == y.material && x.first_instance == y.first_instance &&
                        x.instance_count == y.instance_count && x.break_reason == y.break_reason &&
                        x.light == y.light && x.first_index == y.first_index && x.index_count == y.index_count)
                << "pass " << p << " draw " << d;
        }
    }
}

void expect_same_image(const engine::assets::RgbaImage& a, const engine::assets::RgbaImage& b) {
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    EXPECT_TRUE(a.pixels == b.pixels) << "the images differ";
}

glm::ivec2 pixel_of(const FramePlan& plan, glm::vec3 world, glm::vec2 size) {
    const glm::vec4 clip = plan.camera().constants.view_projection * glm::vec4(world, 1.0f);
    const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size;
    return glm::ivec2(pixel);
}

int luminance(const engine::assets::RgbaImage& image, glm::ivec2 p) {
    if (p.x < 0 || p.y < 0 || p.x >= int(image.width) || p.y >= int(image.height)) {
        ADD_FAILURE() << "pixel " << p.x << "," << p.y << " is outside the image";
        return -1000;
    }
    const std::size_t i = (std::size_t(p.y) * image.width + p.x) * 4;
    return image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2];
}

// A point light 1 above the demo's floor lights a disc of radius sqrt(range^2 - 1): range 2 reaches
// 1.73 from its foot, range 4 reaches 3.87. A floor point 2.3 away is lit by the second alone, one
// 4.1 away by neither.
TEST(EditorScript, ALightsRangeMovesItsFootprintAsGeometrySays) {
    const glm::vec3 light(0.0f, 1.0f, 4.6f); // between the stones (z 3.6) and the view's bottom edge
    const auto script = [&](double range) {
        return json::array(
            {{{"op", "create"}, {"kind", "pointLight"}, {"name", "Lamp"}, {"position", {light.x, light.y, light.z}}},
             {{"op", "set"}, {"component", "Light"}, {"field", "intensity"}, {"value", 8.0}},
             {{"frame", 1}, {"op", "set"}, {"component", "Light"}, {"field", "range"}, {"value", range}}});
    };
    for (const std::string path : {"forward", "deferred"}) {
        SCOPED_TRACE(path);
        const game::DemoRun without = run_with_edits(small("demo", path, 2), json::array(), "footprint-none-" + path);
        const game::DemoRun short_range = run_with_edits(small("demo", path, 2), script(2.0), "footprint-2-" + path);
        const game::DemoRun long_range = run_with_edits(small("demo", path, 2), script(4.0), "footprint-4-" + path);
        ASSERT_EQ(long_range.report["edits"].size(), 3u);
        for (const json& edit : long_range.report["edits"]) EXPECT_TRUE(edit["applied"].get<bool>()) << edit;
        EXPECT_EQ(long_range.report["selection"], "Lamp");
        const glm::vec2 size(320.0f, 180.0f);
        for (const float side : {-1.0f, 1.0f}) {
            const glm::ivec2 near = pixel_of(without.plan, light + glm::vec3(side * 1.0f, -1.0f, 0.0f), size);
            const glm::ivec2 between = pixel_of(without.plan, light + glm::vec3(side * 2.3f, -1.0f, 0.0f), size);
            const glm::ivec2 beyond = pixel_of(without.plan, light + glm::vec3(side * 4.1f, -1.0f, 0.0f), size);
            // 1.0 away: both ranges light it.
            EXPECT_GT(luminance(short_range.image, near), luminance(without.image, near) + 6);
            EXPECT_GT(luminance(long_range.image, near), luminance(short_range.image, near));
            // 2.3 away: only the longer range.
            EXPECT_LE(std::abs(luminance(short_range.image, between) - luminance(without.image, between)), 3);
            EXPECT_GT(luminance(long_range.image, between), luminance(without.image, between) + 6);
            // 4.1 away: neither.
            EXPECT_LE(std::abs(luminance(long_range.image, beyond) - luminance(without.image, beyond)), 3);
        }
        EXPECT_EQ(long_range.validation_errors, 0u);
    }
}

TEST(EditorScript, UndoGivesTheSamePlanAndTheSameBits) {
    for (const std::string path : {"forward", "deferred"}) {
        SCOPED_TRACE(path);
        const game::DemoRun untouched = run_with_edits(small("shadows", path, 3), json::array(), "undo-none-" + path);
        const json script = json::array(
            {{{"op", "select"}, {"name", "cube 0,6"}},
             {{"op", "set"}, {"component", "Transform"}, {"field", "position"}, {"value", {0.0, 2.0, -4.0}}},
             {{"op", "set"}, {"component", "Material"}, {"field", "smoothness"}, {"value", 0.95}},
             {{"op", "rename"}, {"name", "moved cube"}},
             {{"frame", 1}, {"op", "undo"}},
             {{"frame", 1}, {"op", "undo"}},
             {{"frame", 1}, {"op", "undo"}}});
        const game::DemoRun undone = run_with_edits(small("shadows", path, 3), script, "undo-" + path);
        for (const json& edit : undone.report["edits"]) EXPECT_TRUE(edit["applied"].get<bool>()) << edit;
        expect_same_plan(untouched.plan, undone.plan);
        expect_same_image(untouched.image, undone.image);
        EXPECT_EQ(undone.validation_errors, 0u);
        // A delete undone brings the entity back at the end of its components' storages, so the
        // plan lists it elsewhere among objects of equal sort keys: the same bits, not yet the
        // same object order.
        const game::DemoRun deleted = run_with_edits(
            small("shadows", path, 3),
            json::array(
                {{{"op", "select"}, {"name", "sphere 0,7"}}, {{"op", "delete"}}, {{"frame", 1}, {"op", "undo"}}}),
            "undo-delete-" + path);
        expect_same_image(untouched.image, deleted.image);
        EXPECT_EQ(deleted.plan.draw_call_count(), untouched.plan.draw_call_count());
    }
}

// Every stored scene, loaded from its file, saved by the editor and loaded again with --scene,
// plans and renders the same: nothing a frame reads is lost in the file. (The scenes built in code
// alone, peer, the probe variants and empty, lose bits on their first trip through glTF: the
// field of view in radians, for one. Not yet the same bits.)
class SavedScene : public testing::TestWithParam<std::string> {};

TEST_P(SavedScene, LoadsBackToTheSamePlanAndTheSameBits) {
    const std::string scene = GetParam();
    const std::string file = (kOut / ("saved-" + scene + ".gltf")).string();
    std::filesystem::remove(file);
    game::DemoOptions options = small(scene, "deferred", 1);
    options.width = 160;
    options.height = 90;
    const game::DemoRun saved =
        run_with_edits(options, json::array({{{"op", "save"}, {"path", file}}}), "save-" + scene);
    ASSERT_TRUE(saved.report["edits"][0]["applied"].get<bool>()) << saved.report["edits"][0];
    options.scene = file;
    const game::DemoRun loaded = run_with_edits(options, nullptr, "loaded-" + scene);
    expect_same_plan(saved.plan, loaded.plan);
    expect_same_image(saved.image, loaded.image);
    EXPECT_EQ(loaded.validation_errors, 0u);
}

INSTANTIATE_TEST_SUITE_P(EveryStoredScene, SavedScene, testing::ValuesIn(game::stored_scene_names()),
                         [](const auto& info) {
                             std::string name = info.param;
                             for (char& c : name) {
                                 if (c == '-') c = '_';
                             }
                             return name;
                         });

TEST(EditorScript, PickSelectsWhatThePixelShowsInBothPaths) {
    for (const std::string path : {"forward", "deferred"}) {
        SCOPED_TRACE(path);
        const game::DemoRun first = run_with_edits(small("demo", path, 1), json::array(), "pick-view-" + path);
        const glm::ivec2 cube = pixel_of(first.plan, glm::vec3(0.0f, 0.75f, 1.0f), glm::vec2(320.0f, 180.0f));
        const game::DemoRun picked = run_with_edits(
            small("demo", path, 1), json::array({{{"op", "pick"}, {"pixel", {cube.x, cube.y}}}}), "pick-" + path);
        EXPECT_EQ(picked.report["selection"], "green cube");
        const game::DemoRun sky = run_with_edits(
            small("demo", path, 1),
            json::array({{{"op", "select"}, {"name", "red cube"}}, {{"op", "pick"}, {"pixel", {160, 2}}}}),
            "pick-sky-" + path);
        EXPECT_TRUE(sky.report["selection"].is_null()) << sky.report["selection"];
    }
}

} // namespace
