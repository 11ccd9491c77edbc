// The fly camera's math: WASD + QE movement, mouse look, shift and scroll speed. CPU only.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/geometric.hpp>

#include "fly_camera.hpp"

namespace game {
namespace {

constexpr float kEps = 1e-4f;

void expect_near(const glm::vec3& a, const glm::vec3& b) {
    EXPECT_NEAR(a.x, b.x, kEps);
    EXPECT_NEAR(a.y, b.y, kEps);
    EXPECT_NEAR(a.z, b.z, kEps);
}

TEST(FlyCamera, WasdMovesInTheViewPlaneAtItsSpeed) {
    FlyCamera camera; // at the origin looking down -Z, 4 units/s
    update_fly_camera(camera, {.forward = true}, 0.5f);
    expect_near(camera.position, {0.0f, 0.0f, -2.0f});
    update_fly_camera(camera, {.back = true}, 0.5f);
    expect_near(camera.position, {0.0f, 0.0f, 0.0f});
    update_fly_camera(camera, {.right = true}, 0.25f);
    expect_near(camera.position, {1.0f, 0.0f, 0.0f});
    update_fly_camera(camera, {.left = true}, 0.25f);
    expect_near(camera.position, {0.0f, 0.0f, 0.0f});
}

TEST(FlyCamera, QAndEMoveDownAndUpInTheWorld) {
    FlyCamera camera;
    camera.pitch = 0.5f; // looking up: E still goes straight up
    update_fly_camera(camera, {.up = true}, 1.0f);
    expect_near(camera.position, {0.0f, 4.0f, 0.0f});
    update_fly_camera(camera, {.down = true}, 0.5f);
    expect_near(camera.position, {0.0f, 2.0f, 0.0f});
}

TEST(FlyCamera, OppositeKeysCancelAndDiagonalsAreNotFaster) {
    FlyCamera camera;
    update_fly_camera(camera, {.forward = true, .back = true}, 1.0f);
    expect_near(camera.position, {0.0f, 0.0f, 0.0f});
    update_fly_camera(camera, {.forward = true, .right = true}, 1.0f);
    EXPECT_NEAR(glm::length(camera.position), 4.0f, kEps);
}

TEST(FlyCamera, ShiftAndScrollChangeTheSpeed) {
    FlyCamera camera;
    update_fly_camera(camera, {.forward = true, .fast = true}, 1.0f);
    EXPECT_NEAR(camera.position.z, -4.0f * FlyCamera::kFastFactor, kEps);
    update_fly_camera(camera, {.scroll = 2.0f}, 0.0f);
    EXPECT_NEAR(camera.speed, 4.0f * FlyCamera::kScrollFactor * FlyCamera::kScrollFactor, kEps);
    update_fly_camera(camera, {.scroll = -1000.0f}, 0.0f);
    EXPECT_FLOAT_EQ(camera.speed, FlyCamera::kMinSpeed);
}

TEST(FlyCamera, MouseLooksOnlyWithTheRightButtonHeld) {
    FlyCamera camera;
    update_fly_camera(camera, {.mouse_dx = 100.0f, .mouse_dy = 50.0f}, 0.1f);
    EXPECT_EQ(camera.yaw, 0.0f);
    EXPECT_EQ(camera.pitch, 0.0f);
    update_fly_camera(camera, {.look = true, .mouse_dx = 100.0f}, 0.1f);
    EXPECT_LT(camera.yaw, 0.0f);
    EXPECT_GT(camera.forward().x, 0.0f); // moving the mouse right turns right (+X)
    update_fly_camera(camera, {.look = true, .mouse_dy = 100.0f}, 0.1f);
    EXPECT_LT(camera.forward().y, 0.0f); // moving it down looks down
}

TEST(FlyCamera, PitchStopsShortOfStraightUp) {
    FlyCamera camera;
    update_fly_camera(camera, {.look = true, .mouse_dy = -1e6f}, 0.1f);
    EXPECT_FLOAT_EQ(camera.pitch, FlyCamera::kMaxPitch);
}

TEST(FlyCamera, RoundTripsATransformsPose) {
    engine::scene::Transform transform;
    transform.position = {1.0f, 2.0f, 3.0f};
    transform.rotation = glm::angleAxis(0.7f, glm::vec3(0, 1, 0)) * glm::angleAxis(-0.3f, glm::vec3(1, 0, 0));
    const FlyCamera camera = fly_camera_from(transform);
    EXPECT_NEAR(camera.yaw, 0.7f, kEps);
    EXPECT_NEAR(camera.pitch, -0.3f, kEps);
    engine::scene::Transform written;
    apply_fly_camera(camera, written);
    expect_near(written.position, transform.position);
    expect_near(written.rotation * glm::vec3(0, 0, -1), transform.rotation * glm::vec3(0, 0, -1));
}

} // namespace
} // namespace game
