// Spot and point light shadow views as geometry: a spot's frustum holds its cone, a point light's
// six faces together hold its range, and bad lights are clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/render/shadow_views.hpp"
#include "tests/support/expect_error.hpp"

namespace engine::render {
namespace {

bool inside(const DepthViewRequest& view, glm::vec3 world) {
    const glm::vec4 clip = view.projection * view.view * glm::vec4(world, 1.0f);
    if (!(clip.w > 0.0f)) return false;
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return std::abs(ndc.x) <= 1.0f && std::abs(ndc.y) <= 1.0f && ndc.z >= 0.0f && ndc.z <= 1.0f;
}

// A random unit vector, uniform on the sphere.
glm::vec3 random_direction(std::mt19937& random) {
    std::normal_distribution<float> normal(0.0f, 1.0f);
    return glm::normalize(glm::vec3(normal(random), normal(random), normal(random)));
}

TEST(ShadowViews, ASpotLightsViewHoldsItsWholeCone) {
    const glm::vec3 position(1.0f, 4.0f, -2.0f);
    const glm::vec3 direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    const float angle = 50.0f, range = 12.0f;
    const DepthViewRequest view = spot_shadow_view(position, direction, angle, range, 1024, 3);
    EXPECT_EQ(view.size, 1024u);
    EXPECT_EQ(view.map, 3u);
    EXPECT_FALSE(view.orthographic);
    EXPECT_FLOAT_EQ(view.far_plane, range);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const float half = glm::radians(angle * 0.5f);
    int in_cone = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 d = random_direction(random);
        const float distance = view.near_plane * 1.01f + unit(random) * (range * 0.999f - view.near_plane * 1.01f);
        const glm::vec3 p = position + d * distance;
        const bool cone = std::acos(std::clamp(glm::dot(d, direction), -1.0f, 1.0f)) < half * 0.999f &&
                          glm::dot(d, direction) * distance > view.near_plane * 1.01f;
        if (cone) {
            ++in_cone;
            EXPECT_TRUE(inside(view, p)) << "a point of the cone at " << distance << " is outside the map";
        }
    }
    EXPECT_GT(in_cone, 50);
    EXPECT_FALSE(inside(view, position + direction * (range * 1.01f))) << "past the range";
    EXPECT_FALSE(inside(view, position - direction * 2.0f)) << "behind the light";
}

TEST(ShadowViews, APointLightsSixFacesHoldItsRange) {
    const glm::vec3 position(-3.0f, 1.5f, 2.0f);
    const float range = 6.0f;
    const std::array<DepthViewRequest, 6> faces = point_shadow_views(position, range, 512, 1);
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (std::uint32_t f = 0; f < 6; ++f) {
        EXPECT_EQ(faces[f].layer, f) << "layer = Vulkan's cube face";
        EXPECT_EQ(faces[f].map, 1u);
        // The view looks down its -Z: the face's axis.
        const glm::vec3 looks(-faces[f].view[0][2], -faces[f].view[1][2], -faces[f].view[2][2]);
        EXPECT_NEAR(glm::dot(looks, axes[f]), 1.0f, 1e-5f) << "face " << f;
        EXPECT_TRUE(inside(faces[f], position + axes[f] * (range * 0.5f)));
    }
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 2000; ++i) {
        // Beyond the near plane on every axis (a cube of near-plane half size around the light).
        const float distance = faces[0].near_plane * 1.8f + unit(random) * (range * 0.99f - faces[0].near_plane * 1.8f);
        const glm::vec3 p = position + random_direction(random) * distance;
        int seen = 0;
        for (const DepthViewRequest& face : faces) seen += inside(face, p) ? 1 : 0;
        EXPECT_GE(seen, 1) << "a point " << distance << " from the light is in no face";
    }
}

TEST(ShadowViews, BadLightsAreClearErrors) {
    testing::expect_error_containing(
        [] {
            (void)spot_shadow_view({}, {0, 0, 0}, 30.0f, 5.0f, 256);
        },
        "a spot light has no direction");
    testing::expect_error_containing(
        [] {
            (void)spot_shadow_view({}, {0, -1, 0}, 180.0f, 5.0f, 256);
        },
        "angle must be 1..179 degrees");
    testing::expect_error_containing(
        [] {
            (void)spot_shadow_view({}, {0, -1, 0}, 30.0f, 0.0f, 256);
        },
        "a spot light's range must be > 0");
    testing::expect_error_containing([] { (void)point_shadow_views({}, -1.0f, 256); },
                                     "a point light's range must be > 0");
    testing::expect_error_containing([] { (void)point_shadow_views({}, 5.0f, 0); }, "shadow map has no texels");
}

} // namespace
} // namespace engine::render
