// Every model under tests/data/models renders headless (validation on, 0 errors, not blank), loaded
// and rendered as the demo does a scene file (the engine's render harness,
// tests/support/render_harness.hpp), and the Draco-compressed files render like their originals,
// up to quantisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include <glm/glm.hpp>

#include "engine/scene/bounds.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "golden_image.hpp"
#include "render_harness.hpp"

namespace {

using engine::render::RenderingPath;
using engine::testing::RenderRun;
using engine::testing::RenderSettings;

// One forward frame at 160x90.
RenderRun render_model(const std::string& relative) {
    RenderSettings settings;
    settings.path = RenderingPath::Forward;
    return engine::testing::render_scene(engine::testing::model_path(relative), settings);
}

std::size_t distinct_colours(const engine::assets::RgbaImage& image) {
    std::set<std::uint32_t> colours;
    for (std::size_t p = 0; p < image.pixels.size(); p += 4) {
        colours.insert(image.pixels[p] | image.pixels[p + 1] << 8 | image.pixels[p + 2] << 16);
    }
    return colours.size();
}

class ModelRender : public ::testing::TestWithParam<const char*> {};

TEST_P(ModelRender, RendersWithoutValidationErrors) {
    const RenderRun run = render_model(GetParam());
    EXPECT_EQ(run.validation_errors, 0u);
    ASSERT_EQ(run.image.width, 160u);
    EXPECT_GT(run.plan.stats.visible_objects, 0u);
    EXPECT_GT(distinct_colours(run.image), 20u) << "the image looks blank";
}

struct PixelRect {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1; // inclusive; empty while x1 < x0
    void add(int x, int y) {
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
    }
    int width() const { return x1 - x0 + 1; }
    int height() const { return y1 - y0 + 1; }
};

// Where the model's world box lands on the screen, from the world the file loads as (its camera, or
// the framing one made for it): the rectangle around its eight projected corners, in pixels.
PixelRect projected_box(const std::string& relative, std::uint32_t width, std::uint32_t height) {
    const std::unique_ptr<engine::testing::TestScene> world =
        engine::testing::load_test_scene(engine::testing::model_path(relative));
    engine::scene::update_world_transforms(world->registry);
    engine::scene::Bounds bounds = engine::scene::Bounds::empty();
    world->registry.view<const engine::scene::MeshRef, const engine::scene::WorldTransform>().each(
        [&](const engine::scene::MeshRef& mesh, const engine::scene::WorldTransform& transform) {
            bounds = engine::scene::merge_bounds(bounds,
                                                 engine::scene::transform_bounds(mesh.local_bounds, transform.matrix));
        });
    const glm::mat4 camera_world = world->registry.get<engine::scene::WorldTransform>(world->camera).matrix;
    const glm::mat4 view_projection =
        engine::scene::projection_matrix(world->registry.get<engine::scene::Camera>(world->camera),
                                         float(width) / float(height)) *
        engine::scene::view_matrix(camera_world);
    PixelRect rect;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                          (corner & 4) ? bounds.max.z : bounds.min.z);
        const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w; // Vulkan: y down
        rect.add(int(std::floor((ndc.x * 0.5f + 0.5f) * float(width))),
                 int(std::floor((ndc.y * 0.5f + 0.5f) * float(height))));
    }
    return rect;
}

// The model lands where its box projects: the deferred normal view tells geometry from nothing
// exactly (RT2 is cleared to black; a stored unit normal n * 0.5 + 0.5 sums to at least 0.63),
// and the pixels it covers lie within the rectangle of the box's projected corners (a pixel of
// slack) and fill a good part of it (a fox seen from above fills a third of its box's height).
TEST_P(ModelRender, LandsWhereItsBoxProjects) {
    RenderSettings settings;
    settings.path = RenderingPath::Deferred;
    settings.view = engine::render::DebugView::Normal;
    const RenderRun run = engine::testing::render_scene(engine::testing::model_path(GetParam()), settings);
    ASSERT_EQ(run.validation_errors, 0u);
    const engine::assets::RgbaImage& image = run.image;
    const PixelRect box = projected_box(GetParam(), image.width, image.height);
    ASSERT_GT(box.width(), 0);
    const auto drawn = [&](int x, int y) {
        const std::size_t i = (std::size_t(y) * image.width + std::size_t(x)) * 4;
        return image.pixels[i] != 0 || image.pixels[i + 1] != 0 || image.pixels[i + 2] != 0;
    };
    PixelRect covered;
    std::size_t pixels = 0;
    for (std::uint32_t y = 0; y < image.height; ++y) {
        for (std::uint32_t x = 0; x < image.width; ++x) {
            if (!drawn(int(x), int(y))) continue;
            covered.add(int(x), int(y));
            ++pixels;
        }
    }
    ASSERT_GT(pixels, 0u) << "nothing drawn";
    EXPECT_GE(covered.x0, std::max(box.x0, 0) - 1);
    EXPECT_GE(covered.y0, std::max(box.y0, 0) - 1);
    EXPECT_LE(covered.x1, std::min(box.x1, int(image.width) - 1) + 1);
    EXPECT_LE(covered.y1, std::min(box.y1, int(image.height) - 1) + 1);
    const int visible_width = std::min(box.x1, int(image.width) - 1) - std::max(box.x0, 0) + 1;
    const int visible_height = std::min(box.y1, int(image.height) - 1) - std::max(box.y0, 0) + 1;
    EXPECT_GE(covered.width(), visible_width / 4) << "the model fills little of its box's width";
    EXPECT_GE(covered.height(), visible_height / 4) << "the model fills little of its box's height";
}

INSTANTIATE_TEST_SUITE_P(
    RealModels, ModelRender,
    ::testing::Values("Box/glTF/Box.gltf", "Box/glTF_Binary/Box.glb", "Box/glTF_Binary/Box_Draco.glb",
                      "BoxMetaDraco/glTF/BoxMetaDraco.gltf", "CesiumMan/glTF_Binary/CesiumMan.glb",
                      "CesiumMilkTruck/glTF/CesiumMilkTruck.gltf", "CubeScaledInstances/glTF/cube_att.gltf",
                      "Duck/glTF/Duck.gltf", "Duck/glTF_Binary/Duck.glb", "Fox/glTF/Fox.gltf",
                      "draco-compressed/Duck_Draco.glb", "draco-compressed/CesiumMilkTruck_Draco.glb",
                      "draco-compressed/Fox_Draco.glb", "assets/models/armor/armor.gltf"),
    [](const auto& info) {
        std::string name = info.param;
        for (char& c : name) {
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        }
        return name;
    });

// Quantised positions, normals and UVs move edges by a fraction of a pixel and shading by a few
// levels: allow 12/255 on at most 2% of the pixels.
constexpr engine::testing::ImageTolerance kQuantisation{.max_channel_difference = 12, .max_fraction_off = 0.02};

TEST(DracoRender, DuckMatchesItsOriginal) {
    const RenderRun original = render_model("Duck/glTF/Duck.gltf");
    const RenderRun draco = render_model("draco-compressed/Duck_Draco.glb");
    const auto comparison = engine::testing::compare_images(draco.image, original.image, kQuantisation, nullptr);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

TEST(DracoRender, BoxMatchesItsOriginal) {
    const RenderRun original = render_model("Box/glTF_Binary/Box.glb");
    const RenderRun draco = render_model("Box/glTF_Binary/Box_Draco.glb");
    const auto comparison = engine::testing::compare_images(draco.image, original.image, kQuantisation, nullptr);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

} // namespace
