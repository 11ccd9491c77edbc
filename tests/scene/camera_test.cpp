#include "engine/scene/camera.hpp"

#include "engine/scene/transform.hpp"
#include "glm_expect.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

namespace engine::scene {
namespace {

using testing::near;

// View-space point -> normalised device coordinates (after the perspective divide).
glm::vec3 to_ndc(const glm::mat4& projection, glm::vec3 view_point) {
    const glm::vec4 clip = projection * glm::vec4(view_point, 1.0f);
    return glm::vec3(clip) / clip.w;
}

TEST(Camera, PerspectiveDepthIsZeroAtNearAndOneAtFar) {
    Camera camera;
    camera.near_plane = 0.5f;
    camera.far_plane = 200.0f;
    const glm::mat4 projection = projection_matrix(camera, 16.0f / 9.0f);
    // The camera looks down -Z.
    EXPECT_NEAR(to_ndc(projection, {0.0f, 0.0f, -0.5f}).z, 0.0f, 1e-6f);
    EXPECT_NEAR(to_ndc(projection, {0.0f, 0.0f, -200.0f}).z, 1.0f, 1e-5f);
    const float middle = to_ndc(projection, {0.0f, 0.0f, -10.0f}).z;
    EXPECT_GT(middle, 0.0f);
    EXPECT_LT(middle, 1.0f);
}

TEST(Camera, PerspectiveFlipsYForVulkan) {
    Camera camera;
    camera.fov_y_degrees = 90.0f;
    const float aspect = 2.0f;
    const glm::mat4 projection = projection_matrix(camera, aspect);
    // At distance d a 90 degree frustum spans y in [-d, d] and x in [-2d, 2d].
    const glm::vec3 top = to_ndc(projection, {0.0f, 4.0f, -4.0f});
    EXPECT_NEAR(top.y, -1.0f, 1e-5f) << "view-space up is the top of the framebuffer: NDC y = -1";
    const glm::vec3 right = to_ndc(projection, {8.0f, 0.0f, -4.0f});
    EXPECT_NEAR(right.x, 1.0f, 1e-5f) << "x is not flipped";
}

TEST(Camera, OrthographicDepthAndExtent) {
    Camera camera;
    camera.orthographic = true;
    camera.ortho_size = 5.0f;
    camera.near_plane = 1.0f;
    camera.far_plane = 101.0f;
    const glm::mat4 projection = projection_matrix(camera, 1.5f);
    EXPECT_NEAR(to_ndc(projection, {0.0f, 0.0f, -1.0f}).z, 0.0f, 1e-6f);
    EXPECT_NEAR(to_ndc(projection, {0.0f, 0.0f, -101.0f}).z, 1.0f, 1e-6f);
    EXPECT_NEAR(to_ndc(projection, {0.0f, 0.0f, -51.0f}).z, 0.5f, 1e-6f) << "orthographic depth is linear";
    EXPECT_TRUE(near(to_ndc(projection, {7.5f, 5.0f, -3.0f}), {1.0f, -1.0f, to_ndc(projection, {0, 0, -3.0f}).z}));
}

TEST(Camera, ViewMatrixInvertsTheCameraPlacement) {
    Transform placement;
    placement.position = {0.0f, 2.0f, 5.0f};
    placement.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f)); // now looks down -X
    const glm::mat4 world = local_matrix(placement);
    const glm::mat4 view = view_matrix(world);

    EXPECT_TRUE(near(view * world, glm::mat4(1.0f)));
    EXPECT_TRUE(near(glm::vec3(view * glm::vec4(placement.position, 1.0f)), {0.0f, 0.0f, 0.0f}));
    // A point 3 units in front of the camera (along -X in the world) is at view z = -3.
    EXPECT_TRUE(near(glm::vec3(view * glm::vec4(-3.0f, 2.0f, 5.0f, 1.0f)), {0.0f, 0.0f, -3.0f}));
}

TEST(Camera, Defaults) {
    const Camera camera;
    EXPECT_FALSE(camera.orthographic);
    EXPECT_EQ(camera.path, RenderingPathOverride::UseTier);
    EXPECT_LT(camera.near_plane, camera.far_plane);
}

} // namespace
} // namespace engine::scene
