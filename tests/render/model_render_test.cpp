// Every model under tests/data/models renders headless (validation on, 0 errors, not blank), and the
// Draco-compressed files render like their originals, up to quantisation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "demo_app.hpp"
#include "golden_image.hpp"
#include "headless_demo.hpp"

namespace game {
namespace {

DemoRun render_model(const std::string& relative) {
    DemoOptions options = engine::testing::headless_demo(engine::testing::model_path(relative));
    options.path = PathChoice::Forward;
    return run_demo(options);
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
    const DemoRun run = render_model(GetParam());
    EXPECT_EQ(run.validation_errors, 0u);
    ASSERT_EQ(run.image.width, 160u);
    EXPECT_GT(run.report["stats"]["visibleObjects"].get<int>(), 0);
    EXPECT_GT(distinct_colours(run.image), 20u) << "the image looks blank";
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
    const DemoRun original = render_model("Duck/glTF/Duck.gltf");
    const DemoRun draco = render_model("draco-compressed/Duck_Draco.glb");
    const auto comparison = engine::testing::compare_images(draco.image, original.image, kQuantisation, nullptr);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

TEST(DracoRender, BoxMatchesItsOriginal) {
    const DemoRun original = render_model("Box/glTF_Binary/Box.glb");
    const DemoRun draco = render_model("Box/glTF_Binary/Box_Draco.glb");
    const auto comparison = engine::testing::compare_images(draco.image, original.image, kQuantisation, nullptr);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

} // namespace
} // namespace game
