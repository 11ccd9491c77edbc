// The backend on its own, headless with the validation layer on: device selection, offscreen
// rendering and readback, resizing, and that validation errors are really counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>

#include <glm/matrix.hpp>

#include "backend_test_plans.hpp"
#include "engine/assets/mipmaps.hpp"
#include "engine/assets/texture_library.hpp"
#include "engine/core/error.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/render/batching.hpp"
#include "engine/vulkan/backend.hpp"
#include "engine/vulkan/testing.hpp"
#include "expect_error.hpp"
#include "golden_image.hpp"

namespace engine::vulkan {
namespace {

TEST(Backend, ValidationErrorsAreCountedSoTheyCanFailARun) {
    Backend backend(headless(8, 8));
    ASSERT_TRUE(backend.validation_enabled());
    EXPECT_EQ(backend.validation_errors(), 0u);
    provoke_validation_error_for_test(backend);
    EXPECT_EQ(backend.validation_errors(), 1u);
}

// The fault hook (testing.hpp) in-process: a lost device on a frame's submit, then a full heap on
// an upload's allocation, each an engine::DeviceFailure naming the call; the backend goes on to
// render once the fault is spent, and tears down with nothing left alive.
TEST(Backend, InjectedDeviceFaultsAreDeviceFailuresAndLeakNothing) {
    auto errors = std::make_shared<std::atomic<std::uint32_t>>(0);
    BackendOptions options = headless(16, 16);
    options.validation_error_count = errors;
    {
        Backend backend(options);
        backend.render(sky_plan(false));
        ASSERT_TRUE(inject_device_fault_for_test(FaultPoint::Submit, DeviceFault::DeviceLost));
        engine::testing::expect_error_containing([&] { backend.render(sky_plan(false)); },
                                                 "vkQueueSubmit2(context->queue, 1, &submit, frame.fence) returned "
                                                 "VK_ERROR_DEVICE_LOST");
        EXPECT_THROW(
            {
                ASSERT_TRUE(inject_device_fault_for_test(FaultPoint::Allocation, DeviceFault::OutOfDeviceMemory));
                backend.upload_meshes([] {
                    geometry::MeshLibrary library;
                    library.add(geometry::make_cube(1.0f));
                    return library;
                }());
            },
            DeviceFailure);
        backend.render(sky_plan(false), {.capture = true}); // the faults are spent: frames go on
        EXPECT_NEAR(backend.captured().pixels[0], 124, 2);
    }
    EXPECT_EQ(errors->load(), 0u) << "an object was left alive at teardown, or a call was misused";
}

// ctest runs every render test with synchronization validation on (tests/CMakeLists.txt); a
// missing barrier is then a counted validation error like any other.
TEST(Backend, RenderTestsRunWithSynchronizationValidationThatCountsHazards) {
    const char* enables = std::getenv("VK_LAYER_ENABLES");
    ASSERT_NE(enables, nullptr) << "run through ctest: it sets VK_LAYER_ENABLES for the render tests";
    ASSERT_NE(std::string(enables).find("VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT"),
              std::string::npos);
    Backend backend(headless(8, 8));
    EXPECT_EQ(backend.validation_errors(), 0u);
    provoke_sync_hazard_for_test(backend);
    EXPECT_GE(backend.validation_errors(), 1u) << "a write-after-write hazard went unreported";
}

TEST(Backend, RendersHeadlessAndReadsTheOutputBack) {
    Backend backend(headless(32, 16));
    EXPECT_FALSE(backend.device_name().empty());
    backend.render(sky_plan(false), {.capture = true});
    const RgbaImage& image = backend.captured();
    ASSERT_EQ(image.width, 32u);
    ASSERT_EQ(image.height, 16u);
    ASSERT_EQ(image.pixels.size(), 32u * 16u * 4u);
    // Linear 0.2/0.4/0.8 encoded to sRGB by the output format: 124, 170, 231.
    EXPECT_NEAR(image.pixels[0], 124, 2);
    EXPECT_NEAR(image.pixels[1], 170, 2);
    EXPECT_NEAR(image.pixels[2], 231, 2);
    EXPECT_EQ(image.pixels[3], 255);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

TEST(Backend, HdrGoesThroughThePostPassToTheSameColour) {
    Backend backend(headless(16, 16));
    backend.render(sky_plan(true), {.capture = true});
    const RgbaImage& image = backend.captured();
    EXPECT_NEAR(image.pixels[0], 124, 2);
    EXPECT_NEAR(image.pixels[2], 231, 2);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

TEST(Backend, ResizingTheOutputBetweenFramesKeepsRendering) {
    Backend backend(headless(32, 16));
    for (int i = 0; i < 3; ++i) backend.render(sky_plan(false));
    backend.set_output_size(16, 24);
    backend.render(sky_plan(true), {.capture = true});
    EXPECT_EQ(backend.captured().width, 16u);
    EXPECT_EQ(backend.captured().height, 24u);
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

TEST(Backend, DrawsUploadedMeshes) {
    Backend backend(headless(16, 16));
    upload_cube(backend);
    render::FramePlan plan = sky_plan(false);
    add_instance(plan, render::make_object_gpu(glm::mat4(1.0f), 0));
    plan.materials.push_back({glm::vec4(1, 0, 0, 1), glm::vec4(0), 0.0f, 0.0f, 0.5f, 0});
    set_ambient(plan, glm::vec3(1.0f));
    // With no main light the colour is ambient times diffuse, whichever face survives culling.
    plan.views[0].constants.view_projection = cube_in_the_middle();
    plan.passes.insert(plan.passes.begin(), {render::PassId::ForwardBase, {render::DrawCommand{0, 0, 0, 1, 1}}});
    backend.render(plan, {.capture = true});
    const RgbaImage& image = backend.captured();
    const std::size_t centre = (8 * 16 + 8) * 4;
    // Ambient 1 times the dielectric diffuse (0.96) of a red albedo: sRGB(0.96) = 250.
    EXPECT_NEAR(image.pixels[centre + 0], 250, 2);
    EXPECT_EQ(image.pixels[centre + 1], 0);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// Mesh 0 (upload_cube's, 16x16 output) under white ambient light with scene texture 0 as its
// albedo, which the caller uploaded green: the centre pixel is green. Returns the plan it drew.
render::FramePlan draw_textured_cube_expecting_green(Backend& backend) {
    render::FramePlan plan = sky_plan(false);
    add_instance(plan, render::make_object_gpu(glm::mat4(1.0f), 0));
    render::MaterialGpu material{glm::vec4(1.0f), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), 0.0f, 0.0f, 0.5f, 0};
    material.albedo_texture = render::kFirstSceneTexture; // scene texture 0
    plan.materials.push_back(material);
    set_ambient(plan, glm::vec3(1.0f));
    plan.views[0].constants.view_projection = cube_in_the_middle();
    plan.passes.insert(plan.passes.begin(), {render::PassId::ForwardBase, {render::DrawCommand{0, 0, 0, 1, 1}}});
    backend.render(plan, {.capture = true});
    const std::size_t centre = (8 * 16 + 8) * 4;
    EXPECT_EQ(backend.captured().pixels[centre + 0], 0);
    EXPECT_NEAR(backend.captured().pixels[centre + 1], 250, 2); // white albedo x green texel x 0.96
    EXPECT_EQ(backend.validation_errors(), 0u);
    return plan;
}

TEST(Backend, MaterialsSampleTheirUploadedTextures) {
    Backend backend(headless(16, 16));
    upload_cube(backend);
    assets::TextureAsset green;
    green.name = "green";
    green.mips.push_back(assets::RgbaImage{1, 1, {0, 255, 0, 255}});
    backend.upload_textures(std::vector<assets::TextureAsset>{green});
    render::FramePlan plan = draw_textured_cube_expecting_green(backend);

    // A material naming a texture that was never uploaded is an error, not a crash.
    plan.materials[0].albedo_texture = render::kFirstSceneTexture + 5;
    EXPECT_THROW(backend.render(plan), Error);
}

TEST(Backend, CountsTheDeviceMemoryItsBuffersAndImagesHold) {
    Backend backend(headless(16, 16));
    const BackendStats start = backend.stats();
    EXPECT_GT(start.device_allocations, 0); // frame buffers, dummies, the backend's own meshes
    EXPECT_GE(start.device_bytes, start.device_used_bytes);
    EXPECT_GT(start.device_used_bytes, 0);
    // A 256x256 RGBA8 texture (mips as given: one) holds at least its 256 KiB.
    assets::TextureAsset big;
    big.name = "big";
    big.mips.push_back(assets::RgbaImage{256, 256, std::vector<std::uint8_t>(256 * 256 * 4, 128)});
    backend.upload_textures(std::vector<assets::TextureAsset>{big});
    const BackendStats uploaded = backend.stats();
    EXPECT_GE(uploaded.device_used_bytes - start.device_used_bytes, 256 * 256 * 4) << "the staging buffer is gone";
    EXPECT_LT(uploaded.device_used_bytes - start.device_used_bytes, 2 * 256 * 256 * 4);
    EXPECT_LE(uploaded.device_allocations, start.device_allocations + 1) << "at most a block of its own kind";
    EXPECT_GE(uploaded.device_bytes, uploaded.device_used_bytes);
    // Releasing the scene gives it all back (a class's last block stays for the next texture).
    backend.release_scene();
    EXPECT_EQ(backend.stats().device_used_bytes, start.device_used_bytes);
    EXPECT_LE(backend.stats().device_allocations, uploaded.device_allocations);
}

// Buffers and images share a few blocks (memory_allocator.hpp): a hundred small textures add at
// most one block of textures, not a hundred allocations, and freeing them frees their ranges.
TEST(Backend, SubAllocatesManyResourcesFromFewBlocks) {
    Backend backend(headless(16, 16));
    const BackendStats start = backend.stats();
    std::vector<assets::TextureAsset> textures(100);
    for (std::size_t i = 0; i < textures.size(); ++i) {
        textures[i].name = "small " + std::to_string(i);
        textures[i].mips.push_back(assets::RgbaImage{32, 32, std::vector<std::uint8_t>(32 * 32 * 4, 7)});
    }
    backend.upload_textures(textures);
    const BackendStats uploaded = backend.stats();
    EXPECT_EQ(uploaded.images - start.images, 100);
    EXPECT_LE(uploaded.device_allocations - start.device_allocations, 1);
    EXPECT_GE(uploaded.device_used_bytes - start.device_used_bytes, 100 * 32 * 32 * 4);
    backend.release_scene();
    EXPECT_EQ(backend.stats().device_used_bytes, start.device_used_bytes);
}

// A texture marked for block compression (on a device with textureCompressionBC, as lavapipe
// has) is sampled as before, from an eighth of the memory: a 256x256 BC1 map with its mips holds
// 32 KiB + 10 KiB where RGBA8 holds 341 KiB.
TEST(Backend, BlockCompressedTexturesSampleAsTheirPixelsFromLessMemory) {
    Backend backend(headless(16, 16));
    upload_cube(backend);
    const BackendStats start = backend.stats();
    assets::TextureAsset green;
    green.name = "green, BC1";
    assets::RgbaImage top{256, 256, {}};
    for (std::uint32_t i = 0; i < 256 * 256; ++i) top.pixels.insert(top.pixels.end(), {0, 255, 0, 255});
    green.mips = assets::build_mips(top, true);
    green.compression = assets::compression_for(green.mips[0], false);
    ASSERT_EQ(green.compression, assets::TextureCompression::Bc1);
    backend.upload_textures(std::vector<assets::TextureAsset>{green});
    const std::int64_t bytes = backend.stats().device_used_bytes - start.device_used_bytes;
    EXPECT_GE(bytes, 256 * 256 / 2);
    EXPECT_LT(bytes, 256 * 256) << "BC1 holds 4 bits a texel (RGBA8: 32)";
    draw_textured_cube_expecting_green(backend);
}

// The release step after an upload (issue 26, "Memory"): on_uploaded runs once per texture, after
// its copy, and the pixels freed there are not needed for the frames, which sample the device's
// copy; a kept texture keeps its pixels; a released texture or mesh cannot be uploaded again.
TEST(Backend, PixelsAndVerticesReleasedAfterTheUploadStillDraw) {
    Backend backend(headless(16, 16));
    geometry::MeshLibrary meshes;
    const geometry::MeshHandle cube = meshes.add(geometry::make_cube(2.0f));
    backend.upload_meshes(meshes);
    meshes.release_cpu_copy(cube); // what release_uploaded_meshes does to a large mesh
    ASSERT_TRUE(meshes.get(cube).vertices.empty());

    assets::TextureLibrary textures;
    assets::TextureAsset green;
    green.name = "green";
    green.mips.push_back(assets::RgbaImage{2, 2, std::vector<std::uint8_t>(16, 0)});
    for (std::size_t texel = 0; texel < 4; ++texel) {
        green.mips[0].pixels[texel * 4 + 1] = 255;
        green.mips[0].pixels[texel * 4 + 3] = 255;
    }
    textures.add(green);
    green.keep_pixels = true;
    textures.add(green);
    std::vector<std::size_t> uploaded;
    backend.upload_textures(textures.all(), [&](std::size_t texture) {
        uploaded.push_back(texture);
        textures.release_pixels(scene::TextureHandle{static_cast<std::uint32_t>(texture)});
    });
    EXPECT_EQ(uploaded, (std::vector<std::size_t>{0, 1}));
    const assets::TextureAsset& released = textures.get(scene::TextureHandle{0});
    EXPECT_TRUE(released.pixels_released);
    EXPECT_EQ(released.mips[0].pixels.capacity(), 0u) << "the memory goes, not only the size";
    EXPECT_EQ(released.mips[0].width, 2u);
    EXPECT_FALSE(textures.get(scene::TextureHandle{1}).pixels_released);
    EXPECT_EQ(textures.get(scene::TextureHandle{1}).mips[0].pixels.size(), 16u) << "keep_pixels keeps them";

    draw_textured_cube_expecting_green(backend); // scene texture 0: the released one

    backend.release_scene();
    testing::expect_error_containing([&] { backend.upload_textures(textures.all()); },
                                     "texture 'green' has no pixels: they were released");
    testing::expect_error_containing([&] { backend.upload_meshes(meshes); }, "was released after an earlier upload");
}

TEST(Backend, ExecutesDeferredPlansLikeForwardOnes) {
    Backend backend(headless(32, 32));
    ASSERT_TRUE(backend.device_caps().backend_executes_deferred);
    upload_cube(backend);
    for (const bool hdr : {false, true}) {
        backend.render(lit_cube_plan(render::RenderingPath::Forward, hdr), {.capture = true});
        const RgbaImage forward = backend.captured();
        backend.render(lit_cube_plan(render::RenderingPath::Deferred, hdr), {.capture = true});
        const RgbaImage deferred = backend.captured();
        const std::size_t centre = (16 * 32 + 16) * 4;
        EXPECT_GT(deferred.pixels[centre], 150) << "the cube is lit"; // red channel
        EXPECT_NEAR(deferred.pixels[0 + 2], 231, 2) << "the sky is drawn behind it";
        const auto comparison = testing::compare_images(deferred, forward, {.max_channel_difference = 2}, nullptr);
        EXPECT_TRUE(comparison.passed) << (hdr ? "HDR: " : "LDR: ") << comparison.message;
    }
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// The Stats panel's and the report's counters are what the command buffer drew: the cube's 12
// triangles and 24 vertices, one triangle of 3 vertices per full-screen pass, one pipeline bind per
// pipeline used, and every render target's memory.
TEST(Backend, CountsTrianglesVerticesPipelineBindsAndTargetMemory) {
    Backend backend(headless(32, 32));
    upload_cube(backend);
    // Forward LDR: the base pass (the cube) and the skybox.
    const FrameResult forward = backend.render(lit_cube_plan(render::RenderingPath::Forward, false));
    EXPECT_EQ(forward.triangles, 12u + 1u);
    EXPECT_EQ(forward.vertices, 24u + 3u);
    EXPECT_EQ(forward.pipeline_binds, 2u);
    const std::uint64_t colour_and_depth = 32 * 32 * (4 + 4);
    EXPECT_GE(forward.render_target_bytes, colour_and_depth);
    // Forward HDR adds the post pass's triangle and pipeline.
    const FrameResult forward_hdr = backend.render(lit_cube_plan(render::RenderingPath::Forward, true));
    EXPECT_EQ(forward_hdr.triangles, 12u + 1u + 1u);
    EXPECT_EQ(forward_hdr.pipeline_binds, 3u);
    // Deferred LDR: G-buffer (the cube), the directional light, the final pass and the skybox; the
    // four G-buffer targets add 4 bytes a pixel each (the graph keeps the forward frames' images).
    const FrameResult deferred = backend.render(lit_cube_plan(render::RenderingPath::Deferred, false));
    EXPECT_EQ(deferred.triangles, 12u + 1u + 1u + 1u);
    EXPECT_EQ(deferred.vertices, 24u + 3u + 3u + 3u);
    EXPECT_EQ(deferred.pipeline_binds, 4u);
    EXPECT_GE(deferred.render_target_bytes, forward_hdr.render_target_bytes + 4 * 32 * 32 * 4);
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// Depth views (what shadow cascades are) draw their casters into their layer of a depth map,
// before the camera's passes, with the image unchanged: a view whose layer something reads (here
// the frame debugger's read-back) runs first and draws the cube's 12 triangles, and validation
// (synchronization included) stays silent. A view whose layer nothing reads is culled by the graph.
TEST(Backend, DepthViewsDrawTheirCastersIntoTheirMapLayerBeforeTheCamera) {
    Backend backend(headless(32, 32));
    upload_cube(backend);
    for (const render::RenderingPath path : {render::RenderingPath::Deferred, render::RenderingPath::Forward}) {
        render::FramePlan plan = lit_cube_plan(path, false);
        const FrameResult camera_only = backend.render(plan, {.capture = true});
        const RgbaImage camera_image = backend.captured();
        for (std::uint32_t layer = 0; layer < 2; ++layer) {
            render::ViewPlan view = plan.views[0];
            view.kind = render::ViewKind::Depth;
            view.size = 64;
            view.layer = layer;
            plan.views.push_back(view);
            plan.passes.push_back({render::PassId::Shadows, {render::DrawCommand{0, 0, 0, 1, 1}}, 1 + layer});
        }
        for (const std::uint32_t read : {1u, 2u}) {
            const FrameResult with_views = backend.render(plan, {.capture = true, .capture_depth_view = read});
            EXPECT_EQ(with_views.triangles, camera_only.triangles + 12) << "only the view whose layer is read";
            std::vector<std::string> names;
            for (const PassTime& pass : with_views.gpu_pass_ms) names.push_back(pass.name);
            ASSERT_GE(names.size(), 3u);
            EXPECT_EQ(names[0], "depth view " + std::to_string(read));
            EXPECT_EQ(std::count(names.begin(), names.end(), "depth view " + std::to_string(3 - read)), 0);
            EXPECT_EQ(backend.captured().pixels, camera_image.pixels) << "the camera's image is the same";
        }
        const FrameResult unread = backend.render(plan, {.capture = true});
        EXPECT_EQ(unread.triangles, camera_only.triangles) << "no pass reads the depth map: its views are culled";
    }
    render::FramePlan plan = lit_cube_plan(render::RenderingPath::Forward, false);
    render::ViewPlan view = plan.views[0];
    view.kind = render::ViewKind::Depth; // size 0: no map to draw into
    plan.views.push_back(view);
    plan.passes.push_back({render::PassId::Shadows, {render::DrawCommand{0, 0, 0, 1, 1}}, 1});
    testing::expect_error_containing([&] { backend.render(plan); }, "depth view 1 has a 0 texel map");
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// What a depth view draws, as geometry: an orthographic view from (0, 0, 5) down -Z over
// [-4, 4] x [-4, 4] (8 units on 64 texels), near 1, far 9, of upload_cube()'s cube (2 units)
// moved to (1, 0.5, 0). Its front face (z = 1, 4 units from the eye) lies at depth (4 - 1) / 8
// and covers x 0..2, y -0.5..1.5: texel columns 32..47 and, the map's rows running top to bottom
// (+y up), rows 20..35. Everything else keeps the clear depth 1. Read back through the frame
// debugger's depth capture, in layer 1 of its map.
TEST(Backend, ADepthViewsMapHoldsItsCastersDepthWhereTheyStand) {
    Backend backend(headless(16, 16));
    upload_cube(backend);
    render::FramePlan plan = lit_cube_plan(render::RenderingPath::Forward, false);
    render::ViewPlan view;
    view.kind = render::ViewKind::Depth;
    view.constants.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    view.constants.projection =
        glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)) * glm::orthoRH_ZO(-4.0f, 4.0f, -4.0f, 4.0f, 1.0f, 9.0f);
    view.constants.view_projection = view.constants.projection * view.constants.view;
    view.constants.inverse_view_projection = glm::inverse(view.constants.view_projection);
    view.orthographic = true;
    view.size = 64;
    view.layer = 1;
    plan.views.push_back(view);
    add_instance(plan, render::make_object_gpu(glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 0.5f, 0.0f)), 0));
    const auto moved = static_cast<std::uint32_t>(plan.instances.size() - 1);
    plan.passes.insert(plan.passes.begin(), {render::PassId::Shadows, {render::DrawCommand{0, 0, moved, 1, 1}}, 1});
    backend.render(plan, {.capture_depth_view = 1});
    const DepthMap& map = backend.captured_depth();
    ASSERT_EQ(map.width, 64u);
    ASSERT_EQ(map.height, 64u);
    std::size_t covered = 0;
    for (std::uint32_t y = 0; y < 64; ++y) {
        for (std::uint32_t x = 0; x < 64; ++x) {
            const float depth = map.depth[y * 64 + x];
            const bool inside = x >= 32 && x < 48 && y >= 20 && y < 36;
            if (inside) {
                EXPECT_NEAR(depth, 0.375f, 1e-4f) << "texel " << x << "," << y;
                ++covered;
            } else {
                EXPECT_EQ(depth, 1.0f) << "texel " << x << "," << y;
            }
        }
    }
    EXPECT_EQ(covered, 16u * 16u);
    testing::expect_error_containing([&] { backend.render(plan, {.capture_depth_view = 0}); },
                                     "names view 0, which is not a depth view this plan draws");
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// Every backend pass is timed (a timestamp pair inside the frame's own pair): a captured frame
// reports its passes in recording order, each within the frame's GPU time.
TEST(Backend, TimesEachPassOfTheFrame) {
    Backend backend(headless(32, 32));
    ASSERT_TRUE(backend.gpu_timestamps()) << "lavapipe writes timestamps";
    upload_cube(backend);
    const auto names = [](const FrameResult& result) {
        std::vector<std::string> out;
        for (const PassTime& pass : result.gpu_pass_ms) out.push_back(pass.name);
        return out;
    };
    const auto check_times = [](const FrameResult& result) {
        ASSERT_TRUE(result.gpu_ms.has_value());
        double sum = 0.0;
        for (const PassTime& pass : result.gpu_pass_ms) {
            EXPECT_GE(pass.ms, 0.0) << pass.name;
            sum += pass.ms;
        }
        EXPECT_LE(sum, *result.gpu_ms * 1.001 + 1e-3) << "the passes are parts of the frame";
    };
    const FrameResult deferred =
        backend.render(lit_cube_plan(render::RenderingPath::Deferred, false), {.capture = true});
    EXPECT_EQ(names(deferred), (std::vector<std::string>{"gbuffer", "lighting", "forward phases", "capture"}));
    check_times(deferred);
    const FrameResult forward = backend.render(lit_cube_plan(render::RenderingPath::Forward, true), {.capture = true});
    EXPECT_EQ(names(forward), (std::vector<std::string>{"forward", "post", "capture"}));
    check_times(forward);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

TEST(Backend, ResizingBetweenDeferredFramesRemakesTheGBuffer) {
    Backend backend(headless(32, 32));
    upload_cube(backend);
    for (int i = 0; i < 3; ++i) backend.render(lit_cube_plan(render::RenderingPath::Deferred, i % 2 == 1));
    backend.set_output_size(24, 16);
    backend.render(lit_cube_plan(render::RenderingPath::Deferred, false), {.capture = true});
    EXPECT_EQ(backend.captured().width, 24u);
    EXPECT_EQ(backend.captured().height, 16u);
    EXPECT_GT(backend.captured().pixels[(8 * 24 + 12) * 4], 150); // the cube, lit
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

TEST(Backend, ADeferredLdrPlanWithoutItsFinalPassIsAClearError) {
    Backend backend(headless(8, 8));
    upload_cube(backend);
    render::FramePlan plan = lit_cube_plan(render::RenderingPath::Deferred, false);
    std::erase_if(plan.passes, [](const render::PassPlan& p) { return p.id == render::PassId::Final; });
    testing::expect_error_containing([&] { backend.render(plan); }, "final pass");
}

TEST(Backend, ADeferredPlanWithAnOrthographicProjectionIsAClearError) {
    // The light shader rebuilds positions along camera rays; the frontend never plans this.
    Backend backend(headless(8, 8));
    upload_cube(backend);
    render::FramePlan plan = lit_cube_plan(render::RenderingPath::Deferred, false);
    plan.views[0].constants.projection = glm::orthoRH_ZO(-2.0f, 2.0f, -2.0f, 2.0f, 0.5f, 20.0f);
    testing::expect_error_containing([&] { backend.render(plan); }, "perspective projection");
}

TEST(Backend, ALightVolumeNamingAMissingLightIsAClearError) {
    Backend backend(headless(8, 8));
    upload_cube(backend);
    render::FramePlan plan = lit_cube_plan(render::RenderingPath::Deferred, false);
    plan.objects[1].material = 3; // the light instance; the plan has one light
    testing::expect_error_containing([&] { backend.render(plan); }, "light 3 of 1");
}

TEST(Backend, APlanWithAMeshThatWasNeverUploadedIsAClearError) {
    Backend backend(headless(8, 8));
    render::FramePlan plan = sky_plan(false);
    plan.objects.resize(1);
    plan.instances.resize(1);
    plan.materials.resize(1);
    plan.passes.insert(plan.passes.begin(), {render::PassId::ForwardBase, {render::DrawCommand{7, 0, 0, 1, 1}}});
    testing::expect_error_containing([&] { backend.render(plan); }, "mesh 7");
}

TEST(Backend, AnInstanceNamingAMissingObjectIsAClearError) {
    Backend backend(headless(8, 8));
    upload_cube(backend);
    render::FramePlan plan = lit_cube_plan(render::RenderingPath::Forward, false);
    plan.instances[0] = 9;
    testing::expect_error_containing([&] { backend.render(plan); }, "object 9 of 1");
}

// The sky's reflection on a smooth metal cube: forward adds it in the base pass, deferred in the
// reflections pass's full-screen draw ("built-in") or in the G-buffer pass ("no support"); all
// three give the same image, and it is really there (brighter than with the reflection off).
TEST(Backend, SkyReflectionIsTheSameInEveryPathAndMode) {
    Backend backend(headless(32, 32));
    upload_cube(backend);
    const std::size_t centre = (16 * 32 + 16) * 4;
    for (const bool hdr : {false, true}) {
        SCOPED_TRACE(hdr ? "HDR" : "LDR");
        const auto render = [&](render::RenderingPath path, float intensity, bool in_gbuffer) {
            render::FramePlan plan = lit_cube_plan(path, hdr);
            plan.materials[0].metallic = 1.0f;
            plan.materials[0].smoothness = 0.9f;
            // The reflection alone: the light's highlight on so smooth a metal is sharp enough to
            // show the G-buffer's 8-bit smoothness (ExecutesDeferredPlansLikeForwardOnes covers lights).
            plan.lights[0].color_type = glm::vec4(0.0f);
            plan.constants.main_light_color = glm::vec4(0.0f);
            plan.materials[0].albedo = glm::vec4(0.9f, 0.9f, 0.9f, 1.0f);
            plan.constants.reflections = glm::vec4(intensity, in_gbuffer ? 1.0f : 0.0f, 0.0f, 0.0f);
            plan.reflections_in_gbuffer = in_gbuffer;
            if (path == render::RenderingPath::Deferred && !in_gbuffer) {
                plan.passes.insert(plan.passes.begin() + 1,
                                   {render::PassId::Reflections, {render::DrawCommand{render::kFullscreenTriangle}}});
            }
            backend.render(plan, {.capture = true});
            return backend.captured();
        };
        const RgbaImage forward = render(render::RenderingPath::Forward, 1.0f, false);
        const RgbaImage unreflected = render(render::RenderingPath::Forward, 0.0f, false);
        const RgbaImage built_in = render(render::RenderingPath::Deferred, 1.0f, false);
        const RgbaImage no_support = render(render::RenderingPath::Deferred, 1.0f, true);
        EXPECT_GT(forward.pixels[centre + 2], unreflected.pixels[centre + 2] + 20) << "the sky's blue is reflected";
        const testing::ImageTolerance same{.max_channel_difference = hdr ? 2 : 4};
        const auto a = testing::compare_images(built_in, forward, same, nullptr);
        EXPECT_TRUE(a.passed) << "built-in vs forward: " << a.message;
        const auto b = testing::compare_images(no_support, forward, same, nullptr);
        EXPECT_TRUE(b.passed) << "no support vs forward: " << b.message;
    }
    EXPECT_EQ(backend.validation_errors(), 0u);
}

TEST(Backend, AMissingShaderFolderNamesThePath) {
    BackendOptions options = headless(8, 8);
    options.shader_dir = "/nonexistent/shaders";
    testing::expect_error_containing([&] { Backend backend(options); }, "/nonexistent/shaders/");
}

} // namespace
} // namespace engine::vulkan
