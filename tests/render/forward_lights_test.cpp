// Pixel light count: which lights get an additive pass for each object.
#include <gtest/gtest.h>

#include <numeric>

#include "engine/render/forward_lights.hpp"

namespace engine::render {
namespace {

RenderableSoa one_object_at_origin() {
    RenderableSoa r;
    r.world_bounds.push_back({glm::vec3(-0.5f), glm::vec3(0.5f)});
    r.mesh.push_back(0);
    r.material.push_back(0);
    r.mirrored.push_back(0);
    return r;
}

std::vector<std::uint32_t> all(std::size_t n) {
    std::vector<std::uint32_t> v(n);
    std::iota(v.begin(), v.end(), 0u);
    return v;
}

TEST(ForwardLights, TheBrightestDirectionalIsTheMainLight) {
    LightSoa lights;
    lights.push_back(scene::LightType::Point, glm::vec3(0), glm::vec3(0), glm::vec3(50.0f), 10, 0);
    lights.push_back(scene::LightType::Directional, glm::vec3(0), glm::vec3(0, -1, 0), glm::vec3(0.5f), 0, 0);
    lights.push_back(scene::LightType::Directional, glm::vec3(0), glm::vec3(0, -1, 0), glm::vec3(1.0f), 0, 0);
    EXPECT_EQ(pick_main_light(lights, all(3)), 2u);
    EXPECT_EQ(pick_main_light(lights, std::vector<std::uint32_t>{0}), kNoLight);
}

TEST(ForwardLights, TwoDirectionalLightsGiveOneAdditivePass) {
    const RenderableSoa r = one_object_at_origin();
    LightSoa lights;
    lights.push_back(scene::LightType::Directional, glm::vec3(0), glm::vec3(0, -1, 0), glm::vec3(1.0f), 0, 0);
    lights.push_back(scene::LightType::Directional, glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0.5f), 0, 0);
    ObjectLightLists out;
    select_pixel_lights(r, all(1), lights, all(2), 0, 4, out);
    ASSERT_EQ(out.count.size(), 1u);
    EXPECT_EQ(out.count[0], 1);
    EXPECT_EQ(out.lights[out.first[0]], 1u);
    EXPECT_EQ(out.per_pixel[0], 2);
}

TEST(ForwardLights, LightsPastThePixelLightCountAreDroppedByImportance) {
    const RenderableSoa r = one_object_at_origin();
    LightSoa lights;
    lights.push_back(scene::LightType::Directional, glm::vec3(0), glm::vec3(0, -1, 0), glm::vec3(1.0f), 0, 0);
    // Three point lights in range: near and bright beats far and dim.
    lights.push_back(scene::LightType::Point, glm::vec3(4, 0, 0), glm::vec3(0), glm::vec3(1.0f), 10, 0); // 1/4
    lights.push_back(scene::LightType::Point, glm::vec3(1, 0, 0), glm::vec3(0), glm::vec3(1.0f), 10, 0); // 1/1
    lights.push_back(scene::LightType::Point, glm::vec3(2, 0, 0), glm::vec3(0), glm::vec3(4.0f), 10, 0); // 4/2
    // Out of range: never selected.
    lights.push_back(scene::LightType::Point, glm::vec3(50, 0, 0), glm::vec3(0), glm::vec3(100.0f), 5, 0);
    ObjectLightLists out;
    select_pixel_lights(r, all(1), lights, all(5), 0, 3, out); // main + 2 additive
    ASSERT_EQ(out.count[0], 2);
    EXPECT_EQ(out.lights[out.first[0]], 3u);
    EXPECT_EQ(out.lights[out.first[0] + 1], 2u);

    select_pixel_lights(r, all(1), lights, all(5), 0, 1, out); // the main light only
    EXPECT_EQ(out.count[0], 0);
    EXPECT_EQ(out.per_pixel[0], 1);
}

TEST(ForwardLights, ADirectionalLightOutranksAnyLocalLight) {
    const RenderableSoa r = one_object_at_origin();
    LightSoa lights;
    lights.push_back(scene::LightType::Directional, glm::vec3(0), glm::vec3(0, -1, 0), glm::vec3(1.0f), 0, 0);
    lights.push_back(scene::LightType::Point, glm::vec3(0.2f, 0, 0), glm::vec3(0), glm::vec3(1000.0f), 10, 0);
    lights.push_back(scene::LightType::Directional, glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0.1f), 0, 0);
    ObjectLightLists out;
    select_pixel_lights(r, all(1), lights, all(3), 0, 2, out);
    ASSERT_EQ(out.count[0], 1);
    EXPECT_EQ(out.lights[out.first[0]], 2u);
}

} // namespace
} // namespace engine::render
