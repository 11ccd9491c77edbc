// Shader hot reload on a device: a copy of shaders/ is watched, edited and broken while the
// backend renders headless with validation on.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "backend_test_plans.hpp"
#include "engine/vulkan/backend.hpp"
#include "expect_error.hpp"
#include "golden_image.hpp"
#include "shader_test_files.hpp"

namespace engine::vulkan {
namespace {

using engine::testing::ScratchFolder;

// The project's GLSL sources, copied so the test can edit them.
struct WatchedShaders {
    ScratchFolder folder;
    WatchedShaders() { folder.copy_files_from(std::string(ENGINE_SOURCE_DIR) + "/shaders"); }
};

bool every_pixel_is(const RgbaImage& image, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    for (std::size_t p = 0; p < image.pixels.size(); p += 4) {
        if (image.pixels[p] != r || image.pixels[p + 1] != g || image.pixels[p + 2] != b) return false;
    }
    return !image.pixels.empty();
}

RgbaImage render_captured(Backend& backend, const render::FramePlan& plan) {
    backend.render(plan, {.capture = true});
    return backend.captured();
}

bool reloaded(const ShaderReloadStatus& status, const std::string& name) {
    return std::find(status.reloaded.begin(), status.reloaded.end(), name) != status.reloaded.end();
}

const char* const kMagentaPost = R"(#version 460
layout(set = 0, binding = 0) uniform sampler2D hdr_color;
layout(location = 0) in vec2 in_ndc;
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(1.0, 0.0, 1.0, 1.0); }
)";

// The HDR sky plan ends in post.frag, which resolves the whole image into the output.
TEST(ShaderHotReload, AnEditedShaderIsSwappedInAndABrokenOneKeepsTheLastGoodPipeline) {
    WatchedShaders shaders;
    const std::string original_post = shaders.folder.read("post.frag");
    Backend backend(headless(32, 16));
    backend.watch_shaders(shaders.folder.path().string());
    const render::FramePlan plan = sky_plan(true);
    const RgbaImage before = render_captured(backend, plan);
    EXPECT_NEAR(before.pixels[0], 124, 2) << "the sky, resolved by the built post.frag";
    EXPECT_FALSE(backend.poll_shader_changes()) << "nothing changed yet";
    EXPECT_EQ(backend.shader_reload_status().generation, 0u);

    shaders.folder.write("post.frag", kMagentaPost);
    ASSERT_TRUE(backend.poll_shader_changes()) << backend.shader_reload_status().error;
    EXPECT_EQ(backend.shader_reload_status().generation, 1u);
    EXPECT_EQ(backend.shader_reload_status().error, "");
    EXPECT_EQ(backend.shader_reload_status().reloaded, std::vector<std::string>{"post.frag"});
    EXPECT_TRUE(every_pixel_is(render_captured(backend, plan), 255, 0, 255)) << "the new post.frag's colour";

    shaders.folder.write("post.frag",
                         "#version 460\nlayout(location = 0) out vec4 out_color;\n"
                         "void main() { out_color = vec4(not_declared); }\n");
    EXPECT_FALSE(backend.poll_shader_changes());
    const ShaderReloadStatus& failed = backend.shader_reload_status();
    EXPECT_EQ(failed.generation, 1u) << "nothing swapped";
    EXPECT_NE(failed.error.find("shader post.frag: "), std::string::npos) << failed.error;
    EXPECT_NE(failed.error.find("post.frag:3: 'not_declared' : undeclared identifier"), std::string::npos)
        << failed.error;
    EXPECT_TRUE(every_pixel_is(render_captured(backend, plan), 255, 0, 255)) << "the last good pipeline";

    // Restored; this time render() finds the change itself (it polls a few times a second).
    shaders.folder.write("post.frag", original_post);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const RgbaImage restored = render_captured(backend, plan);
    EXPECT_EQ(backend.shader_reload_status().generation, 2u);
    EXPECT_EQ(backend.shader_reload_status().error, "");
    EXPECT_EQ(restored.pixels, before.pixels);
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// lighting.glsl is included by the forward and the deferred shaders: turning its direct light off
// must reach both paths (forward base pass, deferred light pass) and nothing else.
TEST(ShaderHotReload, AnEditedIncludeSwapsEveryShaderThatIncludesItInBothPaths) {
    WatchedShaders shaders;
    auto errors = std::make_shared<std::atomic<std::uint32_t>>(0);
    BackendOptions options = headless(32, 32);
    options.validation_error_count = errors;
    auto owned = std::make_unique<Backend>(options);
    Backend& backend = *owned;
    upload_cube(backend);
    backend.watch_shaders(shaders.folder.path().string());
    const render::FramePlan forward = lit_cube_plan(render::RenderingPath::Forward, false);
    const render::FramePlan deferred = lit_cube_plan(render::RenderingPath::Deferred, false);
    const std::size_t centre = (16 * 32 + 16) * 4;
    const int lit_forward = render_captured(backend, forward).pixels[centre];
    const int lit_deferred = render_captured(backend, deferred).pixels[centre];
    const std::int64_t pipelines = backend.stats().pipelines;

    std::string lighting = shaders.folder.read("lighting.glsl");
    const std::string brdf = "vec3 brdf_direct(Surface s, vec3 to_view, vec3 to_light, vec3 radiance) {";
    ASSERT_NE(lighting.find(brdf), std::string::npos);
    lighting.replace(lighting.find(brdf), brdf.size(), brdf + " return vec3(0.0);");
    shaders.folder.write("lighting.glsl", lighting);
    const auto started = std::chrono::steady_clock::now();
    ASSERT_TRUE(backend.poll_shader_changes()) << backend.shader_reload_status().error;
    std::printf("reload of lighting.glsl: %zu shaders compiled and their pipelines rebuilt in %.1f ms\n",
                backend.shader_reload_status().reloaded.size(),
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
    const ShaderReloadStatus& status = backend.shader_reload_status();
    EXPECT_TRUE(reloaded(status, "forward_base.frag"));
    EXPECT_TRUE(reloaded(status, "forward_add.frag"));
    EXPECT_TRUE(reloaded(status, "deferred_light.frag"));
    EXPECT_FALSE(reloaded(status, "post.frag")) << "it does not include lighting.glsl";
    EXPECT_FALSE(reloaded(status, "fullscreen.vert"));

    const RgbaImage ambient_forward = render_captured(backend, forward);
    const RgbaImage ambient_deferred = render_captured(backend, deferred);
    EXPECT_LT(ambient_forward.pixels[centre] + 40, lit_forward) << "only ambient light is left";
    EXPECT_LT(ambient_deferred.pixels[centre] + 40, lit_deferred);
    const auto parity =
        engine::testing::compare_images(ambient_deferred, ambient_forward, {.max_channel_difference = 2}, nullptr);
    EXPECT_TRUE(parity.passed) << parity.message;
    // Once both frame slots have come round again, the replaced pipelines are freed, not kept.
    backend.render(forward);
    backend.render(forward);
    EXPECT_EQ(backend.stats().pipelines, pipelines);
    EXPECT_EQ(backend.stats().retired, 0u);
    owned.reset();
    EXPECT_EQ(errors->load(), 0u) << "validation errors, those reported at teardown included";
}

TEST(ShaderHotReload, WatchingAFolderThatDoesNotExistIsAClearError) {
    Backend backend(headless(8, 8));
    engine::testing::expect_error_containing([&] { backend.watch_shaders("/nonexistent/shader-sources"); },
                                             "/nonexistent/shader-sources");
}

} // namespace
} // namespace engine::vulkan
