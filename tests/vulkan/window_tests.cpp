// The backend presenting to a real window (under Xvfb, started by tests/support/with_xvfb.sh):
// a swapchain that survives resizes, with validation on.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include <imgui.h>

#include "engine/platform/window.hpp"
#include "engine/vulkan/backend.hpp"
#include "engine/vulkan/testing.hpp"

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

// A backend presenting to `window`, without vsync so the tests do not wait on the display.
BackendOptions windowed(platform::Window& window) {
    BackendOptions options;
    options.window = &window;
    options.vsync = false;
    return options;
}

// The X server applies a size asynchronously: pump events until the framebuffer follows.
void wait_for_size(platform::Window& window, platform::Extent size) {
    for (int tries = 0; tries < 400 && window.framebuffer_size().width != size.width; ++tries) {
        window.poll_events();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

TEST(WindowBackend, PresentsAndSurvivesResizes) {
    ASSERT_TRUE(platform::display_available()) << "run this test through tests/support/with_xvfb.sh";
    platform::Window window("window test", {160, 90});
    Backend backend(windowed(window));
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(backend.render(sky_plan()).rendered);
    EXPECT_EQ(backend.output_width(), 160u);

    for (const platform::Extent size : {platform::Extent{240, 130}, platform::Extent{96, 200}}) {
        window.set_size(size);
        wait_for_size(window, size);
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

// A hundred resizes in a row, each asked for and drawn at once (the X server applies them later,
// so the swapchain is recreated almost every frame, at times for a size that is already stale):
// down to 1x1, thin slivers, twice minimised to 0x0 and back, and acquires and presents answered
// out of date or suboptimal. No frame may fail, nothing may be reported, the objects
// the backend holds are the same before and after, and the last frame, at a settled size, is correct.
TEST(WindowBackend, SurvivesAStormOfAHundredResizes) {
    ASSERT_TRUE(platform::display_available()) << "run this test through tests/support/with_xvfb.sh";
    platform::Window window("resize storm", {160, 90});
    Backend backend(windowed(window));
    // Each frame slot makes its readback buffer on its first capture: capture in every slot first.
    for (int i = 0; i < 4; ++i) backend.render(sky_plan(), {.capture = true});
    backend.wait_idle();
    const BackendStats before = backend.stats();

    std::uint32_t seed = 12345; // a fixed sequence of sizes, the same every run
    const auto next = [&seed](std::uint32_t range) {
        seed = seed * 1664525u + 1013904223u;
        return 1 + (seed >> 8) % range;
    };
    int skipped = 0;
    for (int i = 0; i < 100; ++i) {
        if (i == 30 || i == 70) {
            window.minimise();
            EXPECT_EQ(window.framebuffer_size().width, 0u);
            EXPECT_FALSE(backend.render(sky_plan()).rendered) << "a minimised window draws nothing";
            window.poll_events();
            window.restore();
        }
        platform::Extent size{next(320), next(240)};
        // What a window system answers mid-resize, injected (testing.hpp): the backend recreates
        // its swapchain or skips the frame, and goes on.
        if (i == 50) inject_device_fault_for_test(FaultPoint::Acquire, DeviceFault::SwapchainOutOfDate);
        if (i == 55) inject_device_fault_for_test(FaultPoint::Acquire, DeviceFault::SwapchainSuboptimal);
        if (i == 60) inject_device_fault_for_test(FaultPoint::Present, DeviceFault::SwapchainOutOfDate);
        if (i == 65) inject_device_fault_for_test(FaultPoint::Present, DeviceFault::SwapchainSuboptimal);
        if (i == 10) size = {1, 1};
        if (i == 20) size = {1, 200};
        if (i == 40) size = {300, 1};
        window.set_size(size);
        window.poll_events();
        skipped += backend.render(sky_plan()).rendered ? 0 : 1;
    }
    const platform::Extent last{96, 200};
    window.set_size(last);
    wait_for_size(window, last);
    ASSERT_EQ(window.framebuffer_size().width, last.width);
    for (int i = 0; i < 3; ++i) backend.render(sky_plan());
    backend.render(sky_plan(), {.capture = true});
    EXPECT_EQ(backend.captured().width, last.width);
    EXPECT_EQ(backend.captured().height, last.height);
    EXPECT_NEAR(backend.captured().pixels[0], 188, 2); // sRGB of linear 0.5
    const std::size_t far_corner = backend.captured().pixels.size() - 4;
    EXPECT_NEAR(backend.captured().pixels[far_corner], 188, 2);
    backend.wait_idle();
    const BackendStats after = backend.stats();
    EXPECT_EQ(after.buffers, before.buffers);
    EXPECT_EQ(after.images, before.images);
    EXPECT_EQ(after.pipelines, before.pipelines);
    EXPECT_EQ(after.descriptor_sets, before.descriptor_sets);
    EXPECT_EQ(backend.validation_errors(), 0u);
    std::printf("resize storm: 100 resizes, %d frames skipped (out-of-date swapchain or minimised)\n", skipped);
}

// The ImGui overlay across a resize: its framebuffer follows the new output, the UI stays out of
// the capture unless asked, and nothing trips validation.
TEST(WindowBackend, UiOverlaySurvivesResizesAndStaysOutOfCaptures) {
    ASSERT_TRUE(platform::display_available()) << "run this test through tests/support/with_xvfb.sh";
    platform::Window window("ui test", {160, 90});
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    {
        Backend backend(windowed(window));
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
        wait_for_size(window, {240, 130});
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
