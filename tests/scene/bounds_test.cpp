#include "engine/scene/bounds.hpp"

#include "glm_expect.hpp"

#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace engine::scene {
namespace {

using testing::near;

const Bounds unit_cube{{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}};

TEST(Bounds, CenterAndHalfExtents) {
    const Bounds box{{1.0f, 2.0f, 3.0f}, {3.0f, 6.0f, 4.0f}};
    EXPECT_TRUE(near(box.center(), {2.0f, 4.0f, 3.5f}));
    EXPECT_TRUE(near(box.half_extents(), {1.0f, 2.0f, 0.5f}));
    EXPECT_FALSE(box.is_empty());
    EXPECT_FALSE(Bounds{}.is_empty()) << "the default box is a point at the origin";
}

TEST(Bounds, IdentityLeavesTheBoxAlone) {
    const Bounds result = transform_bounds(unit_cube, glm::mat4(1.0f));
    EXPECT_TRUE(near(result.min, unit_cube.min));
    EXPECT_TRUE(near(result.max, unit_cube.max));
}

TEST(Bounds, TranslateAndScale) {
    const glm::mat4 matrix =
        glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(10.0f, 0.0f, -5.0f)), glm::vec3(2.0f, 3.0f, 0.5f));
    const Bounds result = transform_bounds(unit_cube, matrix);
    EXPECT_TRUE(near(result.min, {8.0f, -3.0f, -5.5f}));
    EXPECT_TRUE(near(result.max, {12.0f, 3.0f, -4.5f}));
}

TEST(Bounds, RotationGrowsTheBoxToFitTheCorners) {
    // A unit cube turned 45 degrees about Z: its corners reach sqrt(2) along X and Y.
    const glm::mat4 matrix = glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    const Bounds result = transform_bounds(unit_cube, matrix);
    const float reach = std::sqrt(2.0f);
    EXPECT_TRUE(near(result.min, {-reach, -reach, -1.0f}));
    EXPECT_TRUE(near(result.max, {reach, reach, 1.0f}));
}

TEST(Bounds, MatchesTransformingAllEightCorners) {
    const Bounds box{{-1.0f, 0.5f, 2.0f}, {3.0f, 1.5f, 2.25f}};
    glm::mat4 matrix = glm::translate(glm::mat4(1.0f), glm::vec3(-2.0f, 7.0f, 1.0f));
    matrix = glm::rotate(matrix, glm::radians(37.0f), glm::normalize(glm::vec3(1.0f, -2.0f, 0.7f)));
    matrix = glm::scale(matrix, glm::vec3(1.5f, -0.5f, 2.0f)); // a mirror, too

    Bounds expected = Bounds::empty();
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 point{corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                              corner & 4 ? box.max.z : box.min.z};
        const glm::vec3 moved = glm::vec3(matrix * glm::vec4(point, 1.0f));
        expected = merge_bounds(expected, Bounds{moved, moved});
    }
    const Bounds result = transform_bounds(box, matrix);
    EXPECT_TRUE(near(result.min, expected.min, 1e-4f));
    EXPECT_TRUE(near(result.max, expected.max, 1e-4f));
}

TEST(Bounds, EmptyStaysEmptyAndMergesAsIdentity) {
    EXPECT_TRUE(Bounds::empty().is_empty());
    EXPECT_TRUE(transform_bounds(Bounds::empty(), glm::mat4(2.0f)).is_empty());
    const Bounds merged = merge_bounds(Bounds::empty(), unit_cube);
    EXPECT_TRUE(near(merged.min, unit_cube.min));
    EXPECT_TRUE(near(merged.max, unit_cube.max));
}

TEST(Bounds, Merge) {
    const Bounds merged =
        merge_bounds(Bounds{{0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}}, Bounds{{-2.0f, 0.5f, 3.0f}, {0.5f, 0.75f, 4.0f}});
    EXPECT_TRUE(near(merged.min, {-2.0f, 0.0f, 0.0f}));
    EXPECT_TRUE(near(merged.max, {1.0f, 1.0f, 4.0f}));
}

} // namespace
} // namespace engine::scene
