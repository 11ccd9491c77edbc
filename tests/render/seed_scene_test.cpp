// The seed's Shadows scene (66 objects, 2 directional lights with soft shadows, ambient 0) against
// the tutorial's draw-call table, with shadows and without (--shadows off), planned without a device.
// The scene is its stored file, assets/scenes/shadows.gltf (tests/support/test_scenes.hpp).
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "test_scenes.hpp"

namespace {

using namespace engine::render;

// Tier 3's shadow settings (four cascades, 150 units); `shadows` Off is the tutorial's "no shadows" row.
FramePlan plan_scene(engine::testing::TestScene& world, RenderingPath path, bool instancing,
                     ShadowSwitch shadows = ShadowSwitch::Off) {
    engine::scene::update_world_transforms(world.registry);
    PlanRequest request;
    request.camera = world.camera;
    request.aspect = 16.0f / 9.0f;
    request.view.path = path;
    request.view.hdr = false;
    request.view.shadows.lights = shadows;
    request.batching.instancing = instancing;
    request.environment = world.environment;
    return plan_frame(world.registry, world.materials, world.meshes, request);
}

std::size_t draws_in(const FramePlan& plan, PassId id) {
    std::size_t n = 0;
    for (const PassPlan& p : plan.passes) n += p.id == id ? p.draws.size() : 0;
    return n;
}

TEST(ShadowsScene, AllSixtySixObjectsAreVisible) {
    auto world = engine::testing::open_test_scene("shadows");
    const FramePlan plan = plan_scene(*world, RenderingPath::Forward, false);
    EXPECT_EQ(plan.stats.renderables, 66u);
    EXPECT_EQ(plan.stats.visible_objects, 66u);
    EXPECT_EQ(plan.stats.directional_lights, 2u);
}

TEST(ShadowsScene, ForwardWithoutInstancingIs133DrawCalls) {
    auto world = engine::testing::open_test_scene("shadows");
    const FramePlan plan = plan_scene(*world, RenderingPath::Forward, false);
    // 66 objects x 2 lights + the skybox; two lights leave forward with no dynamic batching.
    EXPECT_EQ(draws_in(plan, PassId::ForwardBase), 66u);
    EXPECT_EQ(draws_in(plan, PassId::ForwardAdd), 66u);
    EXPECT_EQ(draws_in(plan, PassId::Skybox), 1u);
    EXPECT_EQ(plan.draw_call_count(), 133u);
    for (const DrawCommand& draw : plan.find_pass(PassId::ForwardBase)->draws) {
        if (draw.break_reason != BreakReason::FirstInPass) {
            EXPECT_EQ(draw.break_reason, BreakReason::MultipleLights);
        }
    }
}

TEST(ShadowsScene, DeferredIsAtMostUnitysFiftyFive) {
    auto world = engine::testing::open_test_scene("shadows");
    const FramePlan plan = plan_scene(*world, RenderingPath::Deferred, false);
    EXPECT_LE(plan.draw_call_count(), 55u);
    // Both directional lights in one instanced full-screen draw; one final pass; one sky.
    EXPECT_EQ(draws_in(plan, PassId::Lights), 1u);
    EXPECT_EQ(draws_in(plan, PassId::LightStencil), 0u);
    EXPECT_EQ(draws_in(plan, PassId::Final), 1u);
    EXPECT_EQ(draws_in(plan, PassId::Skybox), 1u);
    // The cubes (24 vertices) batch dynamically; the spheres (561 vertices) cannot.
    EXPECT_LT(draws_in(plan, PassId::GBuffer), 66u);
    EXPECT_GT(plan.stats.batches, 0u);
    std::size_t covered = 0;
    for (const DrawCommand& draw : plan.find_pass(PassId::GBuffer)->draws) covered += draw.batched_objects;
    EXPECT_EQ(covered, 66u);
}

TEST(ShadowsScene, InstancingDrawsFewerInBothPaths) {
    auto world = engine::testing::open_test_scene("shadows");
    for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
        const std::size_t without = plan_scene(*world, path, false).draw_call_count();
        const std::size_t with = plan_scene(*world, path, true).draw_call_count();
        EXPECT_LT(with, without) << path_name(path);
    }
    EXPECT_LE(plan_scene(*world, RenderingPath::Forward, true).draw_call_count(), 7u);
}

TEST(ShadowsScene, DeferredDrawsDoNotGrowWithObjectsTimesLights) {
    auto world = engine::testing::open_test_scene("shadows");
    const std::size_t before = plan_scene(*world, RenderingPath::Deferred, false).draw_call_count();
    // 40 more point lights among the objects: at most two more draws per light batch kind.
    for (int i = 0; i < 40; ++i) {
        const auto e = world->registry.create();
        world->registry.emplace<engine::scene::Transform>(
            e, engine::scene::Transform{glm::vec3(-8.0f + 0.4f * float(i), 1.0f, float(i % 5) - 2.0f)});
        engine::scene::Light light;
        light.type = engine::scene::LightType::Point;
        light.range = 2.0f;
        world->registry.emplace<engine::scene::Light>(e, light);
    }
    const FramePlan after = plan_scene(*world, RenderingPath::Deferred, false);
    EXPECT_EQ(after.stats.point_lights, 40u);
    EXPECT_LE(after.draw_call_count(), before + 4u); // stencil + shade, with and without stencil
    // Forward pays per object per light instead.
    EXPECT_GT(plan_scene(*world, RenderingPath::Forward, false).draw_call_count(), 133u + 40u);
}

TEST(ShadowsScene, WithShadowsForwardIsAtMostUnitys418Draws) {
    auto world = engine::testing::open_test_scene("shadows");
    const FramePlan plan = plan_scene(*world, RenderingPath::Forward, false, ShadowSwitch::Scene);
    EXPECT_EQ(plan.stats.shadowed_lights, 2u);
    EXPECT_EQ(plan.stats.views, 1u + 2u * 4u); // the camera and four cascades a light
    EXPECT_LE(plan.draw_call_count(), 418u);
    // What shadows add to the 133: the cascades' casters, the depth pre-pass, two screen-space passes.
    EXPECT_EQ(draws_in(plan, PassId::ForwardBase), 66u);
    EXPECT_EQ(draws_in(plan, PassId::ForwardAdd), 66u);
    EXPECT_EQ(draws_in(plan, PassId::ScreenShadows), 2u);
    EXPECT_GT(draws_in(plan, PassId::Depth), 0u);
    EXPECT_GT(draws_in(plan, PassId::Shadows), 0u);
    std::printf("forward with shadows: %zu draws (%zu shadow casters, %zu depth pre-pass)\n", plan.draw_call_count(),
                draws_in(plan, PassId::Shadows), draws_in(plan, PassId::Depth));
}

TEST(ShadowsScene, WithShadowsDeferredIsAtMostUnitys291Draws) {
    auto world = engine::testing::open_test_scene("shadows");
    const FramePlan plan = plan_scene(*world, RenderingPath::Deferred, false, ShadowSwitch::Scene);
    EXPECT_LE(plan.draw_call_count(), 291u);
    // Each shadowed light is a draw of its own, reading its own screen-space shadows.
    EXPECT_EQ(draws_in(plan, PassId::Lights), 2u);
    EXPECT_EQ(draws_in(plan, PassId::ScreenShadows), 2u);
    EXPECT_EQ(draws_in(plan, PassId::Depth), 0u); // no forward-only opaque objects
    for (const DrawCommand& draw : plan.find_pass(PassId::Lights)->draws) EXPECT_TRUE(draw.shadowed);
    std::printf("deferred with shadows: %zu draws (%zu shadow casters)\n", plan.draw_call_count(),
                draws_in(plan, PassId::Shadows));
    for (const PassPlan& pass : plan.passes) {
        if (pass.id != PassId::Shadows) continue;
        std::size_t objects = 0;
        for (const DrawCommand& draw : pass.draws) objects += draw.batched_objects;
        std::printf("  view %u: %zu draws, %zu casters\n", pass.view, pass.draws.size(), objects);
    }
}

TEST(ShadowsScene, WithShadowsAndInstancingDeferredIsAtMost40Draws) {
    auto world = engine::testing::open_test_scene("shadows");
    const FramePlan plan = plan_scene(*world, RenderingPath::Deferred, true, ShadowSwitch::Scene);
    EXPECT_LE(plan.draw_call_count(), 40u);
    EXPECT_GT(draws_in(plan, PassId::Shadows), 0u);
}

TEST(ShadowsScene, TheSwitchTurnsEveryLightsShadowsOffAndOn) {
    auto world = engine::testing::open_test_scene("shadows");
    const FramePlan off = plan_scene(*world, RenderingPath::Deferred, false, ShadowSwitch::Off);
    EXPECT_EQ(off.stats.shadowed_lights, 0u);
    EXPECT_EQ(off.views.size(), 1u);
    EXPECT_EQ(off.find_pass(PassId::ScreenShadows), nullptr);
    const FramePlan on = plan_scene(*world, RenderingPath::Deferred, false, ShadowSwitch::On);
    EXPECT_EQ(on.stats.shadowed_lights, 2u);
    for (const ShadowGpu& shadow : on.shadows) EXPECT_GT(shadow.filter.y, 1.0f); // soft: a tent kernel
}

} // namespace
