// Frustum culling without a device: plane extraction for Vulkan clip space, boxes, spheres, cones, lights.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/render/culling.hpp"
#include "engine/scene/camera.hpp"

namespace engine::render {
namespace {

constexpr float kNear = 0.1f;
constexpr float kFar = 100.0f;

// Camera at the origin looking down -Z: 60 degree vertical field of view, square image, so the side
// planes are at |x| = |y| = depth * tan(30 degrees), about 0.577 * depth.
glm::mat4 camera_view_projection(const glm::mat4& camera_world = glm::mat4(1.0f), bool orthographic = false) {
    scene::Camera camera;
    camera.fov_y_degrees = 60.0f;
    camera.near_plane = kNear;
    camera.far_plane = kFar;
    camera.orthographic = orthographic;
    return scene::projection_matrix(camera, 1.0f) * scene::view_matrix(camera_world);
}

Frustum default_frustum() { return frustum_from_view_projection(camera_view_projection()); }

scene::Bounds box_at(glm::vec3 centre, float half = 0.5f) {
    return {centre - glm::vec3(half), centre + glm::vec3(half)};
}

bool box_visible(const Frustum& frustum, const scene::Bounds& box) {
    std::vector<std::uint32_t> visible;
    cull_aabbs(frustum, std::span(&box, 1), visible);
    return visible.size() == 1;
}

// Reference: a box is outside when all eight corners are behind one plane.
bool box_visible_by_corners(const Frustum& frustum, const scene::Bounds& box) {
    for (const glm::vec4& plane : frustum.planes) {
        bool all_behind = true;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p{corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                              corner & 4 ? box.max.z : box.min.z};
            all_behind &= glm::dot(glm::vec3(plane), p) + plane.w < 0.0f;
        }
        if (all_behind) return false;
    }
    return true;
}

TEST(Culling, PlanesAreNormalisedAndPointInwards) {
    const Frustum frustum = default_frustum();
    for (const glm::vec4& plane : frustum.planes) {
        EXPECT_NEAR(glm::length(glm::vec3(plane)), 1.0f, 1e-5f);
        EXPECT_GT(glm::dot(glm::vec3(plane), glm::vec3(0, 0, -10)) + plane.w, 0.0f); // a point straight ahead
    }
}

TEST(Culling, NearPlaneIsClipZAloneAndFarPlaneIsAtFar) {
    // Vulkan depth 0..1: the near plane is z_clip >= 0, i.e. view z <= -near. The OpenGL form
    // (row 3 + row 2) would put it at about -near / 2 on this matrix.
    const Frustum frustum = default_frustum();
    const glm::vec4 near = frustum.planes[Frustum::kNear];
    EXPECT_NEAR(near.x, 0.0f, 1e-6f);
    EXPECT_NEAR(near.y, 0.0f, 1e-6f);
    EXPECT_NEAR(near.z, -1.0f, 1e-6f);
    EXPECT_NEAR(near.w, -kNear, 1e-5f);
    const glm::vec4 far = frustum.planes[Frustum::kFar];
    EXPECT_NEAR(far.z, 1.0f, 1e-6f);
    EXPECT_NEAR(far.w, kFar, 1e-2f);
}

TEST(Culling, TopPlaneBoundsWorldUpDespiteTheYFlip) {
    const Frustum frustum = default_frustum();
    EXPECT_LT(frustum.planes[Frustum::kTop].y, 0.0f); // faces down: things above are behind it
    EXPECT_GT(frustum.planes[Frustum::kBottom].y, 0.0f);
    EXPECT_GT(frustum.planes[Frustum::kLeft].x, 0.0f);
    EXPECT_LT(frustum.planes[Frustum::kRight].x, 0.0f);
}

TEST(Culling, BoxInFrontIsVisible) { EXPECT_TRUE(box_visible(default_frustum(), box_at({0, 0, -10}))); }

TEST(Culling, BoxBehindCameraIsCulled) { EXPECT_FALSE(box_visible(default_frustum(), box_at({0, 0, 10}))); }

TEST(Culling, BoxesOutsideEachSidePlaneAreCulled) {
    const Frustum frustum = default_frustum();
    EXPECT_FALSE(box_visible(frustum, box_at({-10, 0, -10}))); // left
    EXPECT_FALSE(box_visible(frustum, box_at({10, 0, -10})));  // right
    EXPECT_FALSE(box_visible(frustum, box_at({0, 10, -10})));  // above
    EXPECT_FALSE(box_visible(frustum, box_at({0, -10, -10}))); // below
    // Just inside each side plane (half width at depth 10 is about 5.77).
    EXPECT_TRUE(box_visible(frustum, box_at({-5.5f, 0, -10}, 0.1f)));
    EXPECT_TRUE(box_visible(frustum, box_at({5.5f, 0, -10}, 0.1f)));
    EXPECT_TRUE(box_visible(frustum, box_at({0, 5.5f, -10}, 0.1f)));
    EXPECT_TRUE(box_visible(frustum, box_at({0, -5.5f, -10}, 0.1f)));
}

TEST(Culling, BoxStraddlingAPlaneIsVisible) {
    const Frustum frustum = default_frustum();
    EXPECT_TRUE(box_visible(frustum, scene::Bounds{{4, -1, -11}, {8, 1, -9}}));       // the right plane
    EXPECT_TRUE(box_visible(frustum, scene::Bounds{{-1, -1, -101}, {1, 1, -99}}));    // the far plane
    EXPECT_TRUE(box_visible(frustum, scene::Bounds{{-50, -50, -20}, {50, 50, -10}})); // all four sides
}

TEST(Culling, BoxBeyondFarIsCulled) { EXPECT_FALSE(box_visible(default_frustum(), box_at({0, 0, -101}))); }

TEST(Culling, NearPlaneHandling) {
    const Frustum frustum = default_frustum();
    // Between the camera and the near plane: culled (the OpenGL extraction would keep it).
    EXPECT_FALSE(box_visible(frustum, scene::Bounds{{-0.01f, -0.01f, -0.09f}, {0.01f, 0.01f, -0.06f}}));
    // Crossing the near plane, and around the camera: visible.
    EXPECT_TRUE(box_visible(frustum, scene::Bounds{{-0.01f, -0.01f, -0.2f}, {0.01f, 0.01f, -0.05f}}));
    EXPECT_TRUE(box_visible(frustum, box_at({0, 0, 0}, 1.0f)));
}

TEST(Culling, EmptyBoxIsCulled) { EXPECT_FALSE(box_visible(default_frustum(), scene::Bounds::empty())); }

TEST(Culling, AppendsIndicesInIncreasingOrder) {
    const std::vector<scene::Bounds> boxes = {box_at({0, 0, -10}), box_at({0, 0, 10}), box_at({1, 0, -5}),
                                              box_at({0, 0, -200}), box_at({0, 1, -20})};
    std::vector<std::uint32_t> visible = {99};
    cull_aabbs(default_frustum(), boxes, visible);
    EXPECT_EQ(visible, (std::vector<std::uint32_t>{99, 0, 2, 4}));
}

TEST(Culling, RotatedAndMovedCameraCullsInWorldSpace) {
    // Camera at (10, 0, 0) looking down world +X (its -Z turned by -90 degrees about Y).
    const glm::mat4 world =
        glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0)), glm::radians(-90.0f), glm::vec3(0, 1, 0));
    const Frustum frustum = frustum_from_view_projection(camera_view_projection(world));
    EXPECT_TRUE(box_visible(frustum, box_at({20, 0, 0})));
    EXPECT_FALSE(box_visible(frustum, box_at({0, 0, 0})));
    EXPECT_FALSE(box_visible(frustum, box_at({20, 0, 20})));
}

TEST(Culling, OrthographicFrustum) {
    // ortho_size 5: |y| <= 5 and |x| <= 5 at any depth.
    const Frustum frustum = frustum_from_view_projection(camera_view_projection(glm::mat4(1.0f), true));
    EXPECT_TRUE(box_visible(frustum, box_at({4.8f, 0, -50})));
    EXPECT_FALSE(box_visible(frustum, box_at({6, 0, -50})));
    EXPECT_FALSE(box_visible(frustum, box_at({0, 0, 5})));
}

TEST(Culling, ManyBoxesMatchTheCornerReference) {
    const Frustum frustum = frustum_from_view_projection(
        camera_view_projection(glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::normalize(glm::vec3(1, 2, 0)))));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> position(-60.0f, 60.0f);
    std::uniform_real_distribution<float> size(0.0f, 4.0f);
    std::vector<scene::Bounds> boxes(4003); // not a whole number of the culler's blocks
    for (scene::Bounds& box : boxes) {
        box.min = glm::vec3(position(rng), position(rng), position(rng));
        box.max = box.min + glm::vec3(size(rng), size(rng), size(rng));
    }
    std::vector<std::uint32_t> visible;
    cull_aabbs(frustum, boxes, visible);
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
        if (box_visible_by_corners(frustum, boxes[i])) expected.push_back(i);
    }
    EXPECT_EQ(visible, expected);
    EXPECT_GT(expected.size(), 50u); // the case is not trivially all culled
    EXPECT_LT(expected.size(), boxes.size());
}

TEST(Culling, SphereCases) {
    const Frustum frustum = default_frustum();
    EXPECT_TRUE(sphere_visible(frustum, {0, 0, -10}, 1.0f));
    EXPECT_FALSE(sphere_visible(frustum, {0, 0, 10}, 1.0f));
    EXPECT_TRUE(sphere_visible(frustum, {0, 0, 0.5f}, 1.0f)); // around the camera
    EXPECT_FALSE(sphere_visible(frustum, {20, 0, -10}, 1.0f));
    EXPECT_TRUE(sphere_visible(frustum, {20, 0, -10}, 15.0f)); // reaches past the right plane
    EXPECT_FALSE(sphere_visible(frustum, {0, 0, -102}, 1.0f));
    EXPECT_TRUE(sphere_visible(frustum, {0, 0, -100.5f}, 1.0f));
}

TEST(Culling, ConeBoundingSphereHoldsTheCone) {
    const glm::vec3 apex(1, 2, 3);
    const glm::vec3 direction = glm::normalize(glm::vec3(1, -1, 0.5f));
    const glm::vec3 side = glm::normalize(glm::cross(direction, glm::vec3(0, 0, 1)));
    const glm::vec3 up = glm::cross(side, direction);
    const float range = 8.0f;
    for (const float half_degrees : {5.0f, 30.0f, 45.0f, 60.0f, 89.0f}) {
        const float half = glm::radians(half_degrees);
        const BoundingSphere sphere = cone_bounding_sphere(apex, direction * 3.0f, range, half);
        if (half_degrees <= 45.0f) {
            EXPECT_NEAR(sphere.radius, range / (2.0f * std::cos(half)), 1e-4f);
            EXPECT_LT(sphere.radius, range); // tighter than the range sphere
        } else {
            EXPECT_EQ(sphere.radius, range);
        }
        // The boundary (slant lines to the rim) and the far cap.
        for (int step = 0; step <= 16; ++step) {
            for (int around = 0; around < 12; ++around) {
                const float spin = glm::radians(30.0f * static_cast<float>(around));
                const glm::vec3 radial = std::cos(spin) * side + std::sin(spin) * up;
                const float t = static_cast<float>(step) / 16.0f;
                const glm::vec3 on_slant = apex + range * t * (std::cos(half) * direction + std::sin(half) * radial);
                const glm::vec3 on_cap = apex + range * (std::cos(half * t) * direction + std::sin(half * t) * radial);
                EXPECT_LE(glm::length(on_slant - sphere.centre), sphere.radius * (1.0f + 1e-5f));
                EXPECT_LE(glm::length(on_cap - sphere.centre), sphere.radius * (1.0f + 1e-5f));
            }
        }
    }
}

TEST(Culling, ConeCases) {
    const Frustum frustum = default_frustum();
    const float half = glm::radians(15.0f);
    EXPECT_TRUE(cone_visible(frustum, {0, 0, -10}, {0, 0, -1}, 5.0f, half));
    // Behind the camera pointing away: culled; pointing at the view with the range to reach it: visible.
    EXPECT_FALSE(cone_visible(frustum, {0, 0, 5}, {0, 0, 1}, 4.0f, half));
    EXPECT_TRUE(cone_visible(frustum, {0, 0, 5}, {0, 0, -1}, 10.0f, half));
    // Beside the frustum pointing further out: a narrow cone is culled, its range sphere would not be.
    EXPECT_FALSE(cone_visible(frustum, {9, 0, -10}, {1, 0, 0}, 6.0f, half));
    EXPECT_TRUE(sphere_visible(frustum, {9, 0, -10}, 6.0f));
    // A wide cone there falls back to the range sphere: kept.
    EXPECT_TRUE(cone_visible(frustum, {9, 0, -10}, {1, 0, 0}, 6.0f, glm::radians(70.0f)));
}

TEST(Culling, LightsOfEachType) {
    LightSoa lights;
    using scene::LightType;
    const glm::vec3 down(0, -1, 0);
    lights.push_back(LightType::Directional, {0, 0, 50}, {0, 0, 1}, glm::vec3(1), 0.0f, 0.0f); // 0: always
    lights.push_back(LightType::Point, {0, 0, -10}, down, glm::vec3(1), 2.0f, 0.0f);           // 1: in view
    lights.push_back(LightType::Point, {0, 0, 10}, down, glm::vec3(1), 2.0f, 0.0f);            // 2: behind
    lights.push_back(LightType::Point, {0, 0, 10}, down, glm::vec3(1), 12.0f, 0.0f);           // 3: reaches in
    lights.push_back(LightType::Spot, {0, 0, -10}, down, glm::vec3(1), 5.0f, 30.0f);           // 4: in view
    lights.push_back(LightType::Spot, {0, 0, 5}, {0, 0, 1}, glm::vec3(1), 4.0f, 30.0f);        // 5: away
    lights.push_back(LightType::Point, {0, 0, -10}, down, glm::vec3(1), 0.0f, 0.0f);           // 6: no range
    lights.push_back(LightType::Spot, {0, 0, -10}, down, glm::vec3(1), -1.0f, 30.0f);          // 7: no range
    std::vector<std::uint32_t> visible;
    cull_lights(default_frustum(), lights, visible);
    EXPECT_EQ(visible, (std::vector<std::uint32_t>{0, 1, 3, 4}));
}

} // namespace
} // namespace engine::render
