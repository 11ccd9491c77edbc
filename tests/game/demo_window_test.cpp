// The demo in a real window (under Xvfb, started by tests/support/with_xvfb.sh) on lavapipe with
// validation on: scripted key presses go through the same handler as the keyboard, switching tier,
// path, view, HDR and reflections while the panel is drawn, and F12 writes screenshots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "demo_app.hpp"
#include "editor/editor_panels.hpp"
#include "engine/assets/image_io.hpp"
#include "engine/platform/window.hpp"

namespace game {
namespace {

const std::string kOut = ENGINE_TEST_OUTPUT_DIR;

DemoOptions windowed(const std::string& script) {
    DemoOptions options;
    options.scene = "demo";
    options.width = 320;
    options.height = 180;
    options.frames = 30;
    options.vsync = false;
    options.validation = true;
    options.script = script;
    options.screenshot_dir = kOut;
    if (const char* device = std::getenv("ENGINE_DEVICE")) options.device = device;
    return options;
}

// Not blank: a spread of brightness and more than a handful of colours.
void expect_not_blank(const engine::assets::RgbaImage& image) {
    ASSERT_FALSE(image.pixels.empty());
    int darkest = 255, brightest = 0;
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
        const int luma = (image.pixels[i] * 3 + image.pixels[i + 1] * 6 + image.pixels[i + 2]) / 10;
        darkest = std::min(darkest, luma);
        brightest = std::max(brightest, luma);
        colours.insert(image.pixels[i] | image.pixels[i + 1] << 8 | image.pixels[i + 2] << 16);
    }
    EXPECT_GT(brightest - darkest, 40);
    EXPECT_GT(colours.size(), 16u);
}

std::uint64_t pixel_difference(const engine::assets::RgbaImage& a, const engine::assets::RgbaImage& b) {
    std::uint64_t differing = 0;
    for (std::size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i) {
        differing += a.pixels[i] != b.pixels[i] ? 1 : 0;
    }
    return differing;
}

TEST(DemoWindow, ScriptedKeysSwitchEverythingWithoutValidationErrors) {
    ASSERT_TRUE(engine::platform::display_available()) << "run this test through tests/support/with_xvfb.sh";
    for (const char* name : {"/demo-demo-10.png", "/demo-demo-29.png"}) std::remove((kOut + name).c_str());
    const DemoRun run = run_demo(windowed("F1@2,F4@4,V@6,V@7,V@8,V@9,F12@10,F3@12,H@14,R@16,F4@18,F12@29"));
    EXPECT_EQ(run.validation_errors, 0u);

    // Every press reached the key handler at its frame, and the last frame used the result.
    const nlohmann::json& actions = run.report["actions"];
    ASSERT_EQ(actions.size(), 12u) << actions.dump();
    EXPECT_EQ(actions[0]["action"], "tier 1");
    EXPECT_EQ(actions[0]["frame"], 2);
    EXPECT_EQ(actions[1]["action"], "path deferred"); // tier 1 renders forward, so F4 goes deferred
    EXPECT_EQ(actions[5]["action"], "view normal");
    EXPECT_EQ(actions[8]["action"], "hdr off"); // tier 3 has HDR on
    EXPECT_EQ(actions[9]["action"], "reflections no-support");
    EXPECT_EQ(actions[10]["action"], "path forward");
    EXPECT_EQ(run.report["tier"], 3);
    EXPECT_EQ(run.report["path"], "forward");
    EXPECT_EQ(run.report["hdr"], false);
    EXPECT_EQ(run.report["view"], "normal");
    EXPECT_EQ(run.report["width"], 320);
    EXPECT_TRUE(run.report["timings"]["gpuFrameMs"].is_number()) << "lavapipe writes timestamps";

    // F12 in the deferred normal view, then of the shaded forward frame: neither is blank.
    const engine::assets::RgbaImage normals = engine::assets::read_png(kOut + "/demo-demo-10.png");
    const engine::assets::RgbaImage shaded = engine::assets::read_png(kOut + "/demo-demo-29.png");
    // The scene view beside the editor's columns: F12 captures the view alone.
    EXPECT_EQ(shaded.width, std::uint32_t(game::editor::editor_layout(320.0f, 180.0f, true).view.width));
    expect_not_blank(normals);
    expect_not_blank(shaded);
    EXPECT_GT(pixel_difference(normals, shaded), shaded.pixels.size() / 4);
}

TEST(DemoWindow, ThePanelIsInScreenshotsOnlyWhenAsked) {
    ASSERT_TRUE(engine::platform::display_available()) << "run this test through tests/support/with_xvfb.sh";
    DemoOptions options = windowed("F12@5");
    options.frames = 6;
    options.path = PathChoice::Forward;
    const std::string shot = kOut + "/demo-demo-5.png";
    run_demo(options);
    const engine::assets::RgbaImage without = engine::assets::read_png(shot);
    options.ui_in_screenshot = true;
    const DemoRun with_panel = run_demo(options);
    EXPECT_EQ(with_panel.validation_errors, 0u);
    const engine::assets::RgbaImage with = engine::assets::read_png(shot);
    // The panel covers the top-left corner; the scene alone renders the same pixels both times.
    EXPECT_GT(pixel_difference(without, with), without.pixels.size() / 20);
    options.ui_in_screenshot = false;
    run_demo(options);
    EXPECT_EQ(pixel_difference(without, engine::assets::read_png(shot)), 0u);
}

} // namespace
// The editor in a window at 1280x720, driven by clicks and keys given to the panels as a user's:
// a click on the green cube selects it, a click on the Hierarchy panel picks nothing, Ctrl+Z
// undoes a move and Ctrl+Shift+Z redoes it. editor-session.png shows the last frame with the panel.
TEST(DemoWindow, TheEditorTakesClicksAndKeys) {
    ASSERT_TRUE(engine::platform::display_available()) << "run this test through tests/support/with_xvfb.sh";
    const editor::EditorLayout layout = editor::editor_layout(1280.0f, 720.0f, true);
    DemoOptions options = windowed("");
    options.width = 1280;
    options.height = 720;
    options.frames = 1;
    const DemoRun view = run_demo(options);
    // The green cube's centre in window pixels: the view's rectangle, then the camera.
    const glm::vec4 clip = view.plan.camera().constants.view_projection * glm::vec4(0.0f, 0.75f, 1.0f, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const nlohmann::json cube = {layout.view.x + (ndc.x * 0.5f + 0.5f) * layout.view.width,
                                 layout.view.y + (ndc.y * 0.5f + 0.5f) * layout.view.height};
    const nlohmann::json script = nlohmann::json::array(
        {{{"frame", 2}, {"op", "click"}, {"pixel", cube}},
         {{"frame", 4}, {"op", "set"}, {"component", "Transform"}, {"field", "position"}, {"value", {0, 3, 1}}},
         {{"frame", 5}, {"op", "key"}, {"keys", "ctrl+z"}},
         {{"frame", 7}, {"op", "key"}, {"keys", "ctrl+shift+z"}},
         {{"frame", 9}, {"op", "key"}, {"keys", "ctrl+z"}},
         {{"frame", 11}, {"op", "click"}, {"pixel", {layout.hierarchy.x + 40, layout.hierarchy.y + 200}}}});
    const std::string path = kOut + "/editor-session.json";
    {
        std::FILE* file = std::fopen(path.c_str(), "w");
        ASSERT_NE(file, nullptr);
        std::fputs(script.dump().c_str(), file);
        std::fclose(file);
    }
    options.frames = 14;
    options.edit = path;
    options.ui_in_screenshot = true;
    options.screenshot = kOut + "/editor-session.png";
    const DemoRun run = run_demo(options);
    EXPECT_EQ(run.validation_errors, 0u);
    // What the panels did with the input, in order: the pick, the set, undo, redo, undo; the click
    // on the Hierarchy selected no entity by picking (it lands on the panel's list).
    std::vector<std::string> panel_ops;
    for (const nlohmann::json& edit : run.report["edits"]) {
        EXPECT_TRUE(edit["applied"].get<bool>()) << edit;
        if (edit.value("from", "") == "panel") panel_ops.push_back(edit["command"]["op"]);
    }
    EXPECT_EQ(panel_ops, (std::vector<std::string>{"pick", "undo", "redo", "undo"}));
    EXPECT_EQ(run.report["selection"], "green cube");
    // Undone last: the cube is back where the scene has it, so every object's data is the untouched run's.
    ASSERT_EQ(run.plan.objects.size(), view.plan.objects.size());
    EXPECT_EQ(std::memcmp(run.plan.objects.data(), view.plan.objects.data(),
                          run.plan.objects.size() * sizeof(run.plan.objects[0])),
              0);
    const engine::assets::RgbaImage shot = engine::assets::read_png(options.screenshot);
    EXPECT_EQ(shot.width, 1280u);
    expect_not_blank(shot);
}

} // namespace game
