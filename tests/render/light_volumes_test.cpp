// Light volumes without a device: containment of the light's reach, near-plane crossing, batching.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "engine/geometry/primitives.hpp"
#include "engine/render/light_volumes.hpp"
#include "engine/scene/camera.hpp"

namespace engine::render {
namespace {

using scene::LightType;

// Camera at the origin looking down -Z, near plane 0.1.
ViewInfo default_view() {
    scene::Camera camera;
    camera.near_plane = 0.1f;
    camera.far_plane = 100.0f;
    ViewInfo view;
    view.view = glm::mat4(1.0f);
    view.projection = scene::projection_matrix(camera, 1.0f);
    view.view_projection = view.projection * view.view;
    view.near_plane = camera.near_plane;
    view.far_plane = camera.far_plane;
    return view;
}

std::vector<std::uint32_t> all_lights(const LightSoa& lights) {
    std::vector<std::uint32_t> indices(lights.size());
    for (std::uint32_t i = 0; i < indices.size(); ++i) indices[i] = i;
    return indices;
}

LightVolumeSet build(const LightSoa& lights, const ViewInfo& view = default_view()) {
    LightVolumeSet set;
    build_light_volumes(lights, all_lights(lights), view, set);
    return set;
}

// A point in the pyramid's local space lies inside when -1 <= z <= 0 and |x|, |y| <= -z.
bool inside_pyramid(const glm::mat4& model, glm::vec3 world) {
    const glm::vec3 p = glm::vec3(glm::inverse(model) * glm::vec4(world, 1.0f));
    constexpr float eps = 1e-4f;
    return p.z <= eps && p.z >= -1.0f - eps && std::abs(p.x) <= -p.z + eps && std::abs(p.y) <= -p.z + eps;
}

// Largest view depth reach of the point volume beyond its centre: the polyhedron's vertex radius.
float point_reach(float range) { return range / icosphere_inradius(); }

TEST(LightVolume, InradiusIsMeasuredFromTheMesh) {
    // Vertices on the unit sphere, so the faces cut inside it; subdivision 1 leaves them within ~10%.
    const float inradius = icosphere_inradius();
    EXPECT_LT(inradius, 1.0f);
    EXPECT_GT(inradius, 0.85f);
}

TEST(LightVolume, ScaledIcosphereContainsTheRangeSphere) {
    const geometry::MeshData mesh = geometry::make_icosphere(kLightSphereRadius, kLightSphereSubdivisions);
    const glm::vec3 position(3, -2, 7);
    const float range = 4.5f;
    const glm::mat4 model = point_light_volume_model(position, range);
    float closest = 1e9f;
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 a = glm::vec3(model * glm::vec4(mesh.vertices[mesh.indices[i]].position, 1.0f));
        const glm::vec3 b = glm::vec3(model * glm::vec4(mesh.vertices[mesh.indices[i + 1]].position, 1.0f));
        const glm::vec3 c = glm::vec3(model * glm::vec4(mesh.vertices[mesh.indices[i + 2]].position, 1.0f));
        const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
        const float distance = glm::dot(normal, a - position);
        EXPECT_GT(distance, 0.0f) << "face " << i / 3 << " faces inwards";
        EXPECT_GE(distance, range * (1.0f - 1e-5f)) << "face " << i / 3 << " cuts into the light's range";
        closest = std::min(closest, distance);
    }
    EXPECT_NEAR(closest, range, range * 1e-5f); // and no looser than it needs to be
}

TEST(LightVolume, PointLightIsAnIcosphereAtTheLight) {
    LightSoa lights;
    lights.push_back(LightType::Point, {1, 2, -30}, {0, 0, -1}, glm::vec3(1), 5.0f, 0.0f);
    const LightVolumeSet set = build(lights);
    ASSERT_EQ(set.volumes.size(), 1u);
    const LightVolume& volume = set.volumes[0];
    EXPECT_EQ(volume.light, 0u);
    EXPECT_EQ(volume.kind, LightVolumeKind::Sphere);
    EXPECT_FALSE(volume.crosses_near_plane);
    EXPECT_EQ(glm::vec3(volume.model[3]), glm::vec3(1, 2, -30));
    EXPECT_NEAR(volume.model[0][0], 5.0f / icosphere_inradius(), 1e-5f);
    ASSERT_EQ(set.batches.size(), 1u);
    EXPECT_EQ(set.batches[0].kind, LightVolumeKind::Sphere);
    EXPECT_TRUE(set.batches[0].stencil);
}

TEST(LightVolume, SpotLightIsAPyramidAlongItsDirection) {
    LightSoa lights;
    const glm::vec3 position(0, 5, -20);
    const glm::vec3 direction = glm::normalize(glm::vec3(1, -2, -1));
    lights.push_back(LightType::Spot, position, direction, glm::vec3(1), 10.0f, 40.0f);
    const LightVolumeSet set = build(lights);
    ASSERT_EQ(set.volumes.size(), 1u);
    const LightVolume& volume = set.volumes[0];
    EXPECT_EQ(volume.kind, LightVolumeKind::Pyramid);
    EXPECT_FALSE(volume.crosses_near_plane);
    const glm::vec3 apex = glm::vec3(volume.model * glm::vec4(0, 0, 0, 1));
    const glm::vec3 base_centre = glm::vec3(volume.model * glm::vec4(0, 0, -1, 1));
    EXPECT_LT(glm::length(apex - position), 1e-5f);
    EXPECT_LT(glm::length(base_centre - (position + direction * 10.0f)), 1e-4f);
    const float half_width = glm::length(glm::vec3(volume.model[0]));
    EXPECT_NEAR(half_width, 10.0f * std::tan(glm::radians(20.0f)), 1e-4f);
    EXPECT_NEAR(glm::length(glm::vec3(volume.model[1])), half_width, 1e-4f);
    ASSERT_EQ(set.batches.size(), 1u);
    EXPECT_EQ(set.batches[0].kind, LightVolumeKind::Pyramid);
    EXPECT_TRUE(set.batches[0].stencil);
}

TEST(LightVolume, SpotPyramidContainsTheConeAndItsFarCap) {
    const glm::vec3 position(2, 1, -3);
    const float range = 6.0f;
    // Straight up and down too: the rotation switches its helper axis there.
    for (const glm::vec3 raw :
         {glm::vec3(0, 0, -1), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 1, 1), glm::vec3(-3, 0.5f, 2)}) {
        const glm::vec3 direction = glm::normalize(raw);
        for (const float spot_angle : {10.0f, 45.0f, 90.0f, 150.0f}) {
            const float half = glm::radians(spot_angle * 0.5f);
            const glm::mat4 model = spot_light_volume_model(position, direction, range, spot_angle);
            const glm::vec3 helper = std::abs(direction.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            const glm::vec3 side = glm::normalize(glm::cross(direction, helper));
            const glm::vec3 up = glm::cross(side, direction);
            for (int around = 0; around < 24; ++around) {
                const float spin = glm::radians(15.0f * static_cast<float>(around));
                const glm::vec3 radial = std::cos(spin) * side + std::sin(spin) * up;
                for (int step = 0; step <= 10; ++step) {
                    const float t = static_cast<float>(step) / 10.0f;
                    const glm::vec3 on_boundary =
                        position + range * t * (std::cos(half) * direction + std::sin(half) * radial);
                    const glm::vec3 on_cap =
                        position + range * (std::cos(half * t) * direction + std::sin(half * t) * radial);
                    EXPECT_TRUE(inside_pyramid(model, on_boundary)) << spot_angle << " degrees, t " << t;
                    EXPECT_TRUE(inside_pyramid(model, on_cap)) << spot_angle << " degrees, t " << t;
                }
            }
        }
    }
}

TEST(LightVolume, SpotHalfAngleIsClamped) {
    const glm::mat4 model = spot_light_volume_model({0, 0, 0}, {0, 0, -1}, 2.0f, 179.9f);
    const float half_width = glm::length(glm::vec3(model[0]));
    EXPECT_NEAR(half_width, 2.0f * std::tan(glm::radians(kMaxSpotHalfAngleDegrees)), 1e-2f);
    EXPECT_TRUE(std::isfinite(half_width));
}

TEST(LightVolume, DirectionalLightIsFullScreenWithoutStencil) {
    LightSoa lights;
    lights.push_back(LightType::Directional, {0, 0, 0}, {0, -1, 0}, glm::vec3(1), 0.0f, 0.0f);
    const LightVolumeSet set = build(lights);
    ASSERT_EQ(set.volumes.size(), 1u);
    EXPECT_EQ(set.volumes[0].kind, LightVolumeKind::FullScreen);
    EXPECT_EQ(set.volumes[0].model, glm::mat4(1.0f));
    EXPECT_FALSE(set.volumes[0].crosses_near_plane);
    ASSERT_EQ(set.batches.size(), 1u);
    EXPECT_EQ(set.batches[0].kind, LightVolumeKind::FullScreen);
    EXPECT_FALSE(set.batches[0].stencil);
}

TEST(LightVolume, PointLightNearPlaneCrossing) {
    const ViewInfo view = default_view();
    const float range = 2.0f;
    const float reach = point_reach(range);
    auto crosses = [&](glm::vec3 position) {
        LightSoa lights;
        lights.push_back(LightType::Point, position, {0, 0, -1}, glm::vec3(1), range, 0.0f);
        return build(lights, view).volumes[0].crosses_near_plane;
    };
    EXPECT_TRUE(crosses({0, 0, 0}));     // around the camera
    EXPECT_TRUE(crosses({0, 0, 1.5f}));  // behind the camera, camera inside the volume
    EXPECT_TRUE(crosses({5, 0, -1.0f})); // off to the side but straddling the near plane's depth
    // The sphere of range stays clear of the near plane, the polyhedron's corners do not.
    EXPECT_TRUE(crosses({0, 0, -(view.near_plane + range + 0.5f * (reach - range))}));
    EXPECT_FALSE(crosses({0, 0, -(view.near_plane + reach + 0.01f)})); // just in front
    EXPECT_FALSE(crosses({0, 0, -50}));                                // far away
}

TEST(LightVolume, SpotNearPlaneCrossing) {
    const ViewInfo view = default_view();
    auto crosses = [&](glm::vec3 position, glm::vec3 direction) {
        LightSoa lights;
        lights.push_back(LightType::Spot, position, direction, glm::vec3(1), 10.0f, 30.0f);
        return build(lights, view).volumes[0].crosses_near_plane;
    };
    EXPECT_TRUE(crosses({0, 0, -5}, {0, 0, 1}));      // pointing at the camera: the camera is inside it
    EXPECT_FALSE(crosses({0, 0, -5}, {0, 0, -1}));    // pointing away
    EXPECT_TRUE(crosses({0, 0, -0.05f}, {0, 0, -1})); // pointing away, but the apex is before the near plane
    EXPECT_TRUE(crosses({0, 0, 3}, {0, 0, -1}));      // behind the camera shining past it
    EXPECT_FALSE(crosses({0, 0, -40}, {1, 0, 0}));    // far away, sideways
}

TEST(LightVolume, SixtyFourPointLightsMakeOneOrTwoBatches) {
    LightSoa lights;
    for (int i = 0; i < 64; ++i) {
        lights.push_back(LightType::Point, {static_cast<float>(i % 8) * 3.0f - 10.0f, static_cast<float>(i / 8), -30},
                         {0, 0, -1}, glm::vec3(1), 1.0f, 0.0f);
    }
    LightVolumeSet set = build(lights);
    ASSERT_EQ(set.batches.size(), 1u);
    EXPECT_EQ(set.batches[0].count, 64u);
    EXPECT_TRUE(set.batches[0].stencil);

    lights.position[17] = glm::vec3(0.0f); // one around the camera
    set = build(lights);
    ASSERT_EQ(set.batches.size(), 2u);
    EXPECT_TRUE(set.batches[0].stencil);
    EXPECT_EQ(set.batches[0].count, 63u);
    EXPECT_FALSE(set.batches[1].stencil);
    EXPECT_EQ(set.batches[1].count, 1u);
    EXPECT_EQ(set.volumes[set.batches[1].first].light, 17u);
    std::uint32_t draws = 0;
    for (const LightVolumeBatch& batch : set.batches) draws += batch.stencil ? 2 : 1;
    EXPECT_EQ(draws, 3u); // against 128 for two draws per light
}

// Two of every group, shuffled, so that every batch exists and order has to be restored.
LightSoa mixed_lights() {
    LightSoa lights;
    const glm::vec3 white(1);
    lights.push_back(LightType::Spot, {0, 0, -40}, {0, 0, -1}, white, 5.0f, 30.0f); // 0 pyramid, stencil
    lights.push_back(LightType::Point, {0, 0, 0}, {0, 0, -1}, white, 3.0f, 0.0f);   // 1 sphere, crossing
    lights.push_back(LightType::Directional, {}, {0, -1, 0}, white, 0.0f, 0.0f);    // 2 full screen
    lights.push_back(LightType::Point, {0, 0, -40}, {0, 0, -1}, white, 3.0f, 0.0f); // 3 sphere, stencil
    lights.push_back(LightType::Spot, {0, 0, -5}, {0, 0, 1}, white, 10.0f, 30.0f);  // 4 pyramid, crossing
    lights.push_back(LightType::Point, {5, 0, -60}, {0, 0, -1}, white, 3.0f, 0.0f); // 5 sphere, stencil
    lights.push_back(LightType::Directional, {}, {1, -1, 0}, white, 0.0f, 0.0f);    // 6 full screen
    lights.push_back(LightType::Spot, {0, 0, 2}, {0, 0, -1}, white, 10.0f, 30.0f);  // 7 pyramid, crossing
    lights.push_back(LightType::Point, {1, 0, 1}, {0, 0, -1}, white, 3.0f, 0.0f);   // 8 sphere, crossing
    lights.push_back(LightType::Spot, {3, 0, -40}, {1, 0, 0}, white, 5.0f, 30.0f);  // 9 pyramid, stencil
    return lights;
}

TEST(LightVolume, BatchesComeInFixedOrderAndCoverEveryVolumeOnce) {
    const LightSoa lights = mixed_lights();
    // Only some lights visible, out of index order: the volumes keep the order given.
    const std::vector<std::uint32_t> visible = {9, 8, 7, 6, 5, 4, 3, 2, 1, 0};
    LightVolumeSet set;
    build_light_volumes(lights, visible, default_view(), set);
    ASSERT_EQ(set.volumes.size(), visible.size());
    ASSERT_EQ(set.batches.size(), 5u);

    const LightVolumeKind kinds[] = {LightVolumeKind::FullScreen, LightVolumeKind::Sphere, LightVolumeKind::Sphere,
                                     LightVolumeKind::Pyramid, LightVolumeKind::Pyramid};
    const bool stencils[] = {false, true, false, true, false};
    const std::vector<std::vector<std::uint32_t>> expected_lights = {{6, 2}, {5, 3}, {8, 1}, {9, 0}, {7, 4}};
    std::uint32_t next = 0;
    std::set<std::uint32_t> seen;
    for (std::size_t b = 0; b < set.batches.size(); ++b) {
        const LightVolumeBatch& batch = set.batches[b];
        EXPECT_EQ(batch.kind, kinds[b]) << "batch " << b;
        EXPECT_EQ(batch.stencil, stencils[b]) << "batch " << b;
        EXPECT_EQ(batch.first, next) << "batches are contiguous";
        next = batch.first + batch.count;
        std::vector<std::uint32_t> in_batch;
        for (std::uint32_t v = batch.first; v < batch.first + batch.count; ++v) {
            const LightVolume& volume = set.volumes[v];
            EXPECT_EQ(volume.kind, batch.kind);
            if (volume.kind != LightVolumeKind::FullScreen) {
                EXPECT_EQ(volume.crosses_near_plane, !batch.stencil);
            }
            EXPECT_TRUE(seen.insert(volume.light).second) << "light " << volume.light << " twice";
            in_batch.push_back(volume.light);
        }
        EXPECT_EQ(in_batch, expected_lights[b]) << "batch " << b;
    }
    EXPECT_EQ(next, set.volumes.size());
    EXPECT_EQ(seen.size(), visible.size());
}

TEST(LightVolume, EmptyGroupsMakeNoBatch) {
    LightSoa lights;
    lights.push_back(LightType::Spot, {0, 0, -40}, {0, 0, -1}, glm::vec3(1), 5.0f, 30.0f);
    lights.push_back(LightType::Directional, {}, {0, -1, 0}, glm::vec3(1), 0.0f, 0.0f);
    const LightVolumeSet set = build(lights);
    ASSERT_EQ(set.batches.size(), 2u);
    EXPECT_EQ(set.batches[0].kind, LightVolumeKind::FullScreen);
    EXPECT_EQ(set.batches[1].kind, LightVolumeKind::Pyramid);
    EXPECT_TRUE(set.batches[1].stencil);

    LightVolumeSet none;
    build_light_volumes(lights, {}, default_view(), none);
    EXPECT_TRUE(none.volumes.empty());
    EXPECT_TRUE(none.batches.empty());
}

TEST(LightVolume, DeterministicAndAReusedSetIsReplaced) {
    const LightSoa lights = mixed_lights();
    const LightVolumeSet first = build(lights);
    LightVolumeSet reused;
    LightSoa other;
    other.push_back(LightType::Point, {0, 0, -9}, {0, 0, -1}, glm::vec3(1), 1.0f, 0.0f);
    build_light_volumes(other, all_lights(other), default_view(), reused); // leftovers to be replaced
    build_light_volumes(lights, all_lights(lights), default_view(), reused);
    ASSERT_EQ(first.volumes.size(), reused.volumes.size());
    ASSERT_EQ(first.batches.size(), reused.batches.size());
    for (std::size_t i = 0; i < first.volumes.size(); ++i) {
        EXPECT_EQ(first.volumes[i].light, reused.volumes[i].light);
        EXPECT_EQ(first.volumes[i].kind, reused.volumes[i].kind);
        EXPECT_EQ(first.volumes[i].model, reused.volumes[i].model);
        EXPECT_EQ(first.volumes[i].crosses_near_plane, reused.volumes[i].crosses_near_plane);
    }
    for (std::size_t i = 0; i < first.batches.size(); ++i) {
        EXPECT_EQ(first.batches[i].kind, reused.batches[i].kind);
        EXPECT_EQ(first.batches[i].stencil, reused.batches[i].stencil);
        EXPECT_EQ(first.batches[i].first, reused.batches[i].first);
        EXPECT_EQ(first.batches[i].count, reused.batches[i].count);
    }
}

} // namespace
} // namespace engine::render
