#include "engine/scene/light.hpp"
#include "engine/scene/reflection_probe.hpp"

#include "engine/scene/transform.hpp"
#include "glm_expect.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

namespace engine::scene {
namespace {

using testing::near;

TEST(Light, ShinesAlongTheEntitysMinusZ) {
    EXPECT_TRUE(near(light_direction(glm::mat4(1.0f)), {0.0f, 0.0f, -1.0f}));
    Transform sun;
    sun.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f)); // pitch down
    EXPECT_TRUE(near(light_direction(local_matrix(sun)), {0.0f, -1.0f, 0.0f}));
}

TEST(Light, Defaults) {
    const Light light;
    EXPECT_EQ(light.type, LightType::Point);
    EXPECT_EQ(light.shadows, ShadowMode::None);
    EXPECT_GT(light.range, 0.0f);
}

TEST(ReflectionProbe, BoxIsAxisAlignedAroundTheOffsetPosition) {
    ReflectionProbe probe;
    probe.box_size = {4.0f, 2.0f, 6.0f};
    probe.center_offset = {0.0f, 1.0f, 0.0f};
    Transform placement;
    placement.position = {10.0f, 0.0f, 0.0f};
    placement.rotation = glm::angleAxis(glm::radians(45.0f), glm::vec3(0.0f, 1.0f, 0.0f)); // ignored
    placement.scale = glm::vec3(3.0f);                                                     // ignored

    const Bounds box = probe_bounds(probe, local_matrix(placement));
    EXPECT_TRUE(near(box.min, {8.0f, 0.0f, -3.0f}));
    EXPECT_TRUE(near(box.max, {12.0f, 2.0f, 3.0f}));
    EXPECT_FLOAT_EQ(ReflectionProbe{}.blend_distance, 1.0f);
}

} // namespace
} // namespace engine::scene
