#include "engine/scene/transform.hpp"

#include "glm_expect.hpp"

#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

namespace engine::scene {
namespace {

using testing::near;

TEST(Transform, DefaultIsIdentity) {
    const Transform transform;
    EXPECT_TRUE(near(local_matrix(transform), glm::mat4(1.0f)));
    EXPECT_TRUE(transform.parent.is_null());
    EXPECT_TRUE(near(WorldTransform{}.matrix, glm::mat4(1.0f)));
}

TEST(Transform, LocalMatrixIsTranslateRotateScale) {
    Transform transform;
    transform.position = {1.0f, 2.0f, 3.0f};
    transform.rotation = glm::angleAxis(glm::radians(30.0f), glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
    transform.scale = {2.0f, 0.5f, 3.0f};

    const glm::mat4 expected = glm::translate(glm::mat4(1.0f), transform.position) *
                               glm::mat4_cast(transform.rotation) * glm::scale(glm::mat4(1.0f), transform.scale);
    EXPECT_TRUE(near(local_matrix(transform), expected));
}

TEST(Transform, ForwardIsMinusZ) {
    EXPECT_TRUE(near(world_forward(glm::mat4(1.0f)), {0.0f, 0.0f, -1.0f}));
    Transform turned;
    turned.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    turned.scale = glm::vec3(4.0f); // scale does not change the direction, nor its length
    EXPECT_TRUE(near(world_forward(local_matrix(turned)), {-1.0f, 0.0f, 0.0f}));
    turned.position = {5.0f, 6.0f, 7.0f};
    EXPECT_TRUE(near(world_position(local_matrix(turned)), turned.position));
}

} // namespace
} // namespace engine::scene
