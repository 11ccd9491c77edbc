// The plan's plain fields for what the planner decided (FramePlan::light_info,
// reflections_in_gbuffer, volume_lights, DrawCommand::probe): filled wherever the GPU data they
// stand beside is written, and saying the same as it.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "engine/render/frame_planner.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "planner_world.hpp"

namespace engine::render {
namespace {

// The light kind the shaders read (LightGpu::color_type.w: 0 directional, 1 point, 2 spot).
LightKind gpu_kind(const LightGpu& light) { return static_cast<LightKind>(static_cast<int>(light.color_type.w)); }

// Every light-volume and tiled-lighting instance: the light FramePlan::volume_lights names and
// the one its object's material names, which the shaders read.
void expect_volume_lights_match_objects(const FramePlan& plan) {
    for (const PassPlan& pass : plan.passes) {
        if (pass.id != PassId::Lights && pass.id != PassId::LightStencil && pass.id != PassId::LightTiles) continue;
        for (const DrawCommand& draw : pass.draws) {
            ASSERT_LE(draw.first_volume_light + draw.instance_count, plan.volume_lights.size());
            for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
                const std::uint32_t light = plan.volume_lights[draw.first_volume_light + i];
                EXPECT_LT(light, plan.lights.size());
                EXPECT_EQ(light, plan.objects[plan.instances[draw.first_instance + i]].material);
            }
            if (draw.shadowed) {
                EXPECT_EQ(plan.volume_lights[draw.first_volume_light], draw.light);
            }
        }
    }
}

TEST(PlanSemantics, LightInfoGivesEachLightsKindAndShadowKernel) {
    PlannerWorld world;
    world.add_object(glm::vec3(0));
    world.add_light(scene::LightType::Directional, glm::vec3(0), 5.0f, scene::ShadowMode::Soft);
    world.add_light(scene::LightType::Point, glm::vec3(1, 0, 1), 4.0f, scene::ShadowMode::Hard);
    world.add_light(scene::LightType::Spot, glm::vec3(0, 3, 0), 8.0f);
    for (const int soft_kernel : {3, 5}) {
        ShadowSettings shadows;
        shadows.soft_kernel = soft_kernel;
        const FramePlan plan = world.plan(RenderingPath::Deferred, false, {}, {}, shadows);
        ASSERT_EQ(plan.lights.size(), 3u);
        ASSERT_EQ(plan.light_info.size(), plan.lights.size());
        std::vector<LightKind> kinds;
        for (std::size_t i = 0; i < plan.lights.size(); ++i) {
            const LightGpu& light = plan.lights[i];
            const LightInfo& info = plan.light_info[i];
            EXPECT_EQ(info.kind, gpu_kind(light));
            kinds.push_back(info.kind);
            if (light.shadow == kNoShadow) {
                EXPECT_EQ(info.shadow_kernel, 0u);
                EXPECT_EQ(info.kind, LightKind::Spot); // the one light without shadows
            } else {
                ASSERT_LT(light.shadow, plan.shadows.size());
                EXPECT_FLOAT_EQ(static_cast<float>(info.shadow_kernel), plan.shadows[light.shadow].filter.y);
                EXPECT_EQ(info.shadow_kernel, info.kind == LightKind::Directional ? std::uint32_t(soft_kernel) : 1u);
            }
        }
        std::sort(kinds.begin(), kinds.end());
        EXPECT_EQ(kinds, (std::vector<LightKind>{LightKind::Directional, LightKind::Point, LightKind::Spot}));
    }
    // Shadows off: every light unshadowed, kernel 0.
    ShadowSettings off;
    off.lights = ShadowSwitch::Off;
    const FramePlan unshadowed = world.plan(RenderingPath::Forward, false, {}, {}, off);
    ASSERT_EQ(unshadowed.light_info.size(), 3u);
    for (const LightInfo& info : unshadowed.light_info) EXPECT_EQ(info.shadow_kernel, 0u);
}

TEST(PlanSemantics, ReflectionsInTheGBufferOnlyUnderNoSupportInDeferred) {
    PlannerWorld world;
    world.add_object(glm::vec3(0));
    EXPECT_FALSE(world.plan(RenderingPath::Deferred).reflections_in_gbuffer);
    world.deferred_reflections = DeferredReflections::NoSupport;
    const FramePlan no_support = world.plan(RenderingPath::Deferred);
    EXPECT_TRUE(no_support.reflections_in_gbuffer);
    EXPECT_EQ(no_support.constants.reflections.y, 1.0f);
    EXPECT_EQ(no_support.find_pass(PassId::Reflections), nullptr);
    const FramePlan forward = world.plan(RenderingPath::Forward);
    EXPECT_FALSE(forward.reflections_in_gbuffer);
    EXPECT_EQ(forward.constants.reflections.y, 0.0f);
}

// Volumes: every visible light is one instance of one batch (a marked batch's stencil and light
// draws share its range); tiled: the unshadowed ones are the dispatch's instances.
TEST(PlanSemantics, VolumeLightsNameEachInstancesLight) {
    PlannerWorld world;
    world.add_object(glm::vec3(0));
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    world.add_light(scene::LightType::Directional, glm::vec3(0), 5.0f, scene::ShadowMode::Hard);
    for (int i = 0; i < 4; ++i) world.add_light(scene::LightType::Point, glm::vec3(float(i) - 2.0f, 0, -2), 2.0f);
    world.add_light(scene::LightType::Point, glm::vec3(0, 0, 9.5f), 3.0f); // around the camera: no stencil
    world.add_light(scene::LightType::Spot, glm::vec3(0, 3, 0), 8.0f, scene::ShadowMode::Soft);
    for (const LightingMode lighting : {LightingMode::Volumes, LightingMode::Tiled}) {
        SCOPED_TRACE(lighting_mode_name(lighting));
        world.lighting = lighting;
        const FramePlan plan = world.plan(RenderingPath::Deferred);
        expect_volume_lights_match_objects(plan);
        // Each light once over the Lights and LightTiles draws.
        std::vector<std::uint32_t> shaded;
        for (const PassPlan& pass : plan.passes) {
            if (pass.id != PassId::Lights && pass.id != PassId::LightTiles) continue;
            for (const DrawCommand& draw : pass.draws) {
                for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
                    shaded.push_back(plan.volume_lights[draw.first_volume_light + i]);
                }
            }
        }
        std::sort(shaded.begin(), shaded.end());
        std::vector<std::uint32_t> every(plan.lights.size());
        for (std::uint32_t i = 0; i < every.size(); ++i) every[i] = i;
        EXPECT_EQ(shaded, every);
        EXPECT_EQ(plan.volume_lights.size(), plan.lights.size());
    }
    // The forward path has no volumes.
    EXPECT_TRUE(world.plan(RenderingPath::Forward).volume_lights.empty());
}

TEST(PlanSemantics, ProbeBoxesNameTheirProbe) {
    PlannerWorld world;
    world.add_object(glm::vec3(0));
    for (const float size : {4.0f, 10.0f, 6.0f}) {
        const ecs::Entity e = world.registry.create();
        world.registry.emplace<scene::Transform>(e, scene::Transform{glm::vec3(0)});
        scene::ReflectionProbe probe;
        probe.box_size = glm::vec3(size);
        world.registry.emplace<scene::ReflectionProbe>(e, probe);
    }
    const FramePlan plan = world.plan(RenderingPath::Deferred);
    const PassPlan* reflections = plan.find_pass(PassId::Reflections);
    ASSERT_NE(reflections, nullptr);
    ASSERT_EQ(reflections->draws.size(), 4u); // the sky, then the three boxes
    EXPECT_EQ(reflections->draws[0].probe, kNoProbe);
    std::vector<float> sizes;
    for (std::size_t d = 1; d < reflections->draws.size(); ++d) {
        const DrawCommand& box = reflections->draws[d];
        EXPECT_EQ(box.mesh, kUnitCube);
        ASSERT_LT(box.probe, plan.probes.size());
        EXPECT_EQ(box.probe, plan.objects[plan.instances[box.first_instance]].material);
        const ProbeGpu& probe = plan.probes[box.probe];
        sizes.push_back(probe.box_max_projection.x - probe.box_min_blend.x);
    }
    // Each probe once, larger boxes first.
    EXPECT_EQ(sizes, (std::vector<float>{10.0f, 6.0f, 4.0f}));
    // Geometry draws name no probe.
    for (const DrawCommand& draw : plan.find_pass(PassId::GBuffer)->draws) EXPECT_EQ(draw.probe, kNoProbe);
}

} // namespace
} // namespace engine::render
