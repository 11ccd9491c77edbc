// Directional shadow cascades as geometry: each holds its slice of the camera's view, their sizes
// do not change when the camera turns, their maps move in whole texels when it moves, and they
// reach back to casters between the slice and the light.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/render/extract.hpp"
#include "engine/render/shadow_cascades.hpp"
#include "engine/scene/camera.hpp"
#include "tests/support/expect_error.hpp"

namespace engine::render {
namespace {

// A perspective camera at `eye` looking along `forward` (60 degrees, 16:9, near 0.3, far 500).
ViewInfo camera_at(glm::vec3 eye, glm::vec3 forward) {
    scene::Camera camera;
    camera.fov_y_degrees = 60.0f;
    camera.near_plane = 0.3f;
    camera.far_plane = 500.0f;
    ViewInfo view;
    view.position = eye;
    view.forward = glm::normalize(forward);
    view.view = glm::lookAt(eye, eye + view.forward, glm::vec3(0.0f, 1.0f, 0.0f));
    view.projection = scene::projection_matrix(camera, 16.0f / 9.0f);
    view.view_projection = view.projection * view.view;
    view.near_plane = camera.near_plane;
    view.far_plane = camera.far_plane;
    return view;
}

const glm::vec3 kSun = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.5f));

glm::vec4 clip(const ShadowCascade& cascade, glm::vec3 world) {
    return cascade.view.projection * cascade.view.view * glm::vec4(world, 1.0f);
}

TEST(ShadowCascades, UnitysSplitRatios) {
    EXPECT_EQ(cascade_split_ratios(1).size(), 1u);
    const auto two = cascade_split_ratios(2);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_NEAR(two[0], 1.0f / 3.0f, 1e-6f);
    const auto four = cascade_split_ratios(4);
    ASSERT_EQ(four.size(), 4u);
    EXPECT_FLOAT_EQ(four[0], 0.067f);
    EXPECT_FLOAT_EQ(four[1], 0.2f);
    EXPECT_FLOAT_EQ(four[2], 0.467f);
    EXPECT_FLOAT_EQ(four[3], 1.0f);
    testing::expect_error_containing([] { (void)cascade_split_ratios(3); }, "3 cascades: Unity's are 1, 2 or 4");
}

TEST(ShadowCascades, EachCascadeHoldsItsSliceOfTheView) {
    const ViewInfo camera = camera_at(glm::vec3(2.0f, 3.0f, 10.0f), glm::vec3(0.2f, -0.3f, -1.0f));
    const std::vector<ShadowCascade> cascades =
        directional_cascades(camera, kSun, {.shadow_distance = 100.0f, .cascades = 4, .resolution = 1024}, {});
    ASSERT_EQ(cascades.size(), 4u);
    const float tan_y = std::tan(glm::radians(30.0f));
    const float tan_x = tan_y * 16.0f / 9.0f;
    const glm::mat4 camera_world = glm::inverse(camera.view);
    const glm::vec3 right(camera_world[0]), up(camera_world[1]);
    for (std::size_t i = 0; i < cascades.size(); ++i) {
        const ShadowCascade& c = cascades[i];
        SCOPED_TRACE(i);
        EXPECT_EQ(c.view.layer, i);
        EXPECT_TRUE(c.view.orthographic);
        EXPECT_FLOAT_EQ(c.split_far, (i == 3 ? 1.0f : cascade_split_ratios(4)[i]) * 100.0f);
        if (i > 0) {
            EXPECT_FLOAT_EQ(c.split_near, cascades[i - 1].split_far) << "slices follow each other";
        }
        // All eight corners of the slice land inside the cascade's map, depth included.
        for (const float d : {c.split_near, c.split_far}) {
            for (const float sx : {-1.0f, 1.0f}) {
                for (const float sy : {-1.0f, 1.0f}) {
                    const glm::vec3 corner =
                        camera.position + camera.forward * d + right * (sx * d * tan_x) + up * (sy * d * tan_y);
                    const glm::vec4 p = clip(c, corner);
                    EXPECT_LE(std::abs(p.x), 1.0f + 1e-4f);
                    EXPECT_LE(std::abs(p.y), 1.0f + 1e-4f);
                    EXPECT_GE(p.z, -1e-4f);
                    EXPECT_LE(p.z, 1.0f + 1e-4f);
                }
            }
        }
        EXPECT_NEAR(c.texel_size, 2.0f * c.sphere_radius / 1024.0f, 1e-6f);
    }
}

TEST(ShadowCascades, TurningTheCameraKeepsTheCascadeSizes) {
    const glm::vec3 eye(0.0f, 2.0f, 0.0f);
    const CascadeSettings settings{.shadow_distance = 60.0f, .cascades = 4, .resolution = 2048};
    const auto ahead = directional_cascades(camera_at(eye, glm::vec3(0, 0, -1)), kSun, settings, {});
    const auto turned = directional_cascades(camera_at(eye, glm::vec3(1, -0.4f, 0.3f)), kSun, settings, {});
    ASSERT_EQ(ahead.size(), turned.size());
    for (std::size_t i = 0; i < ahead.size(); ++i) {
        EXPECT_FLOAT_EQ(ahead[i].sphere_radius, turned[i].sphere_radius) << "cascade " << i;
        EXPECT_FLOAT_EQ(ahead[i].texel_size, turned[i].texel_size);
    }
}

TEST(ShadowCascades, MovingTheCameraMovesTheMapsInWholeTexels) {
    // A fixed world point's position in the map changes by whole texels, however little the camera
    // moves: the texel grid is fixed in the light's space, so edges do not crawl.
    const CascadeSettings settings{.shadow_distance = 50.0f, .cascades = 2, .resolution = 512};
    const glm::vec3 point(1.234f, 0.5f, -7.89f);
    const auto before =
        directional_cascades(camera_at(glm::vec3(0, 2, 0), glm::vec3(0, -0.2f, -1)), kSun, settings, {});
    for (const float step : {0.001f, 0.013f, 0.37f}) {
        const auto after =
            directional_cascades(camera_at(glm::vec3(step, 2, -step), glm::vec3(0, -0.2f, -1)), kSun, settings, {});
        for (std::size_t i = 0; i < before.size(); ++i) {
            const float texels_x = (clip(after[i], point).x - clip(before[i], point).x) * 0.5f * 512.0f;
            const float texels_y = (clip(after[i], point).y - clip(before[i], point).y) * 0.5f * 512.0f;
            EXPECT_NEAR(texels_x, std::round(texels_x), 2e-2f) << "step " << step << " cascade " << i;
            EXPECT_NEAR(texels_y, std::round(texels_y), 2e-2f) << "step " << step << " cascade " << i;
        }
    }
}

TEST(ShadowCascades, ViewsReachBackToCastersBetweenTheSliceAndTheLight) {
    // A tall tower far above and behind: outside the camera's view, between its slice and the sun.
    const ViewInfo camera = camera_at(glm::vec3(0, 1, 0), glm::vec3(0, -0.1f, -1));
    const scene::Bounds casters{glm::vec3(-100.0f, 0.0f, -100.0f), glm::vec3(100.0f, 80.0f, 100.0f)};
    const auto cascades = directional_cascades(camera, kSun, {.shadow_distance = 40.0f, .cascades = 1}, casters);
    ASSERT_EQ(cascades.size(), 1u);
    const ShadowCascade& c = cascades[0];
    // The point up the sun's ray from the slice's centre, at the casters' top, is in the map.
    const float up_to_top = (80.0f - c.sphere_centre.y) / -kSun.y;
    const glm::vec4 p = clip(c, c.sphere_centre - kSun * up_to_top);
    EXPECT_GE(p.z, -1e-4f) << "a caster as high as the casters' bounds is in front of the near plane";
    EXPECT_LE(std::abs(p.x), 1.0f);
    EXPECT_LE(std::abs(p.y), 1.0f);
    const auto unbounded = directional_cascades(camera, kSun, {.shadow_distance = 40.0f, .cascades = 1}, {});
    EXPECT_LT(clip(unbounded[0], c.sphere_centre - kSun * up_to_top).z, 0.0f) << "without casters it does not reach";
}

TEST(ShadowCascades, BadSettingsAreClearErrors) {
    const ViewInfo camera = camera_at(glm::vec3(0.0f), glm::vec3(0, 0, -1));
    testing::expect_error_containing([&] { (void)directional_cascades(camera, glm::vec3(0.0f), {}, {}); },
                                     "the light has no direction");
    testing::expect_error_containing([&] { (void)directional_cascades(camera, kSun, {.shadow_distance = 0.1f}, {}); },
                                     "does not reach past the camera's near plane");
    testing::expect_error_containing([&] { (void)directional_cascades(camera, kSun, {.resolution = 1023}, {}); },
                                     "must be even");
    ViewInfo ortho = camera;
    ortho.orthographic = true;
    testing::expect_error_containing([&] { (void)directional_cascades(ortho, kSun, {}, {}); }, "orthographic");
}

} // namespace
} // namespace engine::render
