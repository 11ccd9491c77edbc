// The backend presenting to a real window (under Xvfb, started by tests/support/with_xvfb.sh):
// a swapchain that survives resizes, with validation on.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <imgui.h>

#include "engine/platform/window.hpp"
#include "engine/vulkan/backend.hpp"

namespace engine::vulkan {
namespace {

render::FramePlan sky_plan() {
    render::FramePlan plan;
    plan.views.push_back(render::ViewPlan{
        .constants = {glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f), glm::vec4(0.0f)}});
    plan.constants.sky_zenith = plan.constants.sky_horizon = plan.constants.ground = glm::vec4(0.5f);
    plan.passes.push_back({render::PassId::Skybox, {render::DrawCommand{render::kFullscreenTriangle}}});
    return plan;
}

TEST(WindowBackend, PresentsAndSurvivesResizes) {
    ASSERT_TRUE(platform::display_available()) << "run this test through tests/support/with_xvfb.sh";
    platform::Window window("window test", {160, 90});
    BackendOptions options;
    options.window = &window;
    options.vsync = false;
    Backend backend(options);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(backend.render(sky_plan()).rendered);
    EXPECT_EQ(backend.output_width(), 160u);

    for (const platform::Extent size : {platform::Extent{240, 130}, platform::Extent{96, 200}}) {
        window.set_size(size);
        // The X server applies the size asynchronously: pump events until the framebuffer follows.
        for (int tries = 0; tries < 200 && window.framebuffer_size().width != size.width; ++tries) {
            window.poll_events();
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        ASSERT_EQ(window.framebuffer_size().width, size.width);
        int rendered = 0;
        for (int i = 0; i < 4; ++i) rendered += backend.render(sky_plan()).rendered ? 1 : 0;
        EXPECT_GE(rendered, 3); // at most one frame skipped for an out-of-date swapchain
        EXPECT_EQ(backend.output_width(), size.width);
        EXPECT_EQ(backend.output_height(), size.height);
    }
    backend.render(sky_plan(), {.capture = true});
    EXPECT_EQ(backend.captured().width, 96u);
    EXPECT_NEAR(backend.captured().pixels[0], 188, 2); // sRGB of linear 0.5
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// The ImGui overlay across a resize: its framebuffer follows the new output, the UI stays out of
// the capture unless asked, and nothing trips validation.
TEST(WindowBackend, UiOverlaySurvivesResizesAndStaysOutOfCaptures) {
    ASSERT_TRUE(platform::display_available()) << "run this test through tests/support/with_xvfb.sh";
    platform::Window window("ui test", {160, 90});
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    {
        BackendOptions options;
        options.window = &window;
        options.vsync = false;
        Backend backend(options);
        backend.enable_ui();
        const auto frame = [&](bool ui_in_capture) {
            backend.begin_ui_frame();
            ImGui::NewFrame();
            ImGui::SetNextWindowPos(ImVec2(0, 0));
            ImGui::Begin("panel");
            ImGui::Text("some text to draw");
            ImGui::End();
            ImGui::Render();
            return backend.render(sky_plan(), {.capture = true, .draw_ui = true, .ui_in_capture = ui_in_capture});
        };
        for (int i = 0; i < 2; ++i) frame(false);
        const RgbaImage without = backend.captured();
        frame(true);
        EXPECT_NE(backend.captured().pixels, without.pixels); // the panel is in this capture
        EXPECT_NEAR(without.pixels[0], 188, 2);               // and not in the other: sky only

        window.set_size({240, 130});
        for (int tries = 0; tries < 200 && window.framebuffer_size().width != 240; ++tries) {
            window.poll_events();
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        int rendered = 0;
        for (int i = 0; i < 4; ++i) rendered += frame(true).rendered ? 1 : 0;
        EXPECT_GE(rendered, 3);
        EXPECT_EQ(backend.captured().width, 240u);
        backend.wait_idle();
        EXPECT_EQ(backend.validation_errors(), 0u);
    }
    ImGui::DestroyContext();
}

} // namespace
} // namespace engine::vulkan
