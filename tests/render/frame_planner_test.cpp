// plan_frame without a device: what the forward plan contains for a small world.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "engine/core/error.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"

namespace engine::render {
namespace {

struct SmallWorld {
    ecs::Registry registry;
    scene::MaterialTable materials;
    ecs::Entity camera;

    SmallWorld() {
        camera = registry.create();
        registry.emplace<scene::Transform>(camera, scene::Transform{glm::vec3(0, 0, 5)});
        registry.emplace<scene::Camera>(camera, scene::Camera{});
    }
    ecs::Entity add_object(std::uint32_t mesh, scene::MaterialHandle material, glm::vec3 position) {
        const ecs::Entity e = registry.create();
        registry.emplace<scene::Transform>(e, scene::Transform{position});
        registry.emplace<scene::MeshRef>(e, scene::MeshRef{scene::MeshHandle{mesh}, {glm::vec3(-1), glm::vec3(1)}});
        registry.emplace<scene::MaterialRef>(e, scene::MaterialRef{material});
        return e;
    }
    ecs::Entity add_light(scene::LightType type, float intensity, glm::quat rotation) {
        const ecs::Entity e = registry.create();
        registry.emplace<scene::Transform>(e, scene::Transform{glm::vec3(0), rotation});
        scene::Light light;
        light.type = type;
        light.intensity = intensity;
        registry.emplace<scene::Light>(e, light);
        return e;
    }
    FramePlan plan(bool hdr = false, RenderingPath path = RenderingPath::Forward) {
        scene::update_world_transforms(registry);
        PlanRequest request;
        request.camera = camera;
        request.hdr = hdr;
        request.path = path;
        return plan_frame(registry, materials, request);
    }
};

TEST(FramePlanner, OneForwardBaseDrawPerObjectThenTheSky) {
    SmallWorld world;
    const scene::MaterialHandle red = world.materials.add(scene::Material{.albedo = {1, 0, 0, 1}});
    world.add_object(0, red, glm::vec3(1, 0, 0));
    world.add_object(1, red, glm::vec3(-1, 0, 0));
    const FramePlan plan = world.plan();
    ASSERT_EQ(plan.passes.size(), 2u);
    EXPECT_EQ(plan.passes[0].id, PassId::ForwardBase);
    EXPECT_EQ(plan.passes[0].draws.size(), 2u);
    EXPECT_EQ(plan.passes[1].id, PassId::Skybox);
    EXPECT_EQ(plan.draw_call_count(), 3u);
    ASSERT_EQ(plan.objects.size(), 2u);
    ASSERT_EQ(plan.materials.size(), 1u);
    EXPECT_EQ(plan.materials[0].albedo, glm::vec4(1, 0, 0, 1));
    // Each draw points at its own object, whose model matrix carries the world position.
    for (const DrawCommand& draw : plan.passes[0].draws) {
        EXPECT_EQ(draw.instance_count, 1u);
        const glm::vec4 translation = plan.objects[draw.first_object].model[3];
        EXPECT_FLOAT_EQ(std::abs(translation.x), 1.0f);
    }
    EXPECT_EQ(plan.passes[0].draws[0].break_reason, BreakReason::FirstInPass);
}

TEST(FramePlanner, HdrAddsThePostPassThatResolvesToTheOutput) {
    SmallWorld world;
    const FramePlan plan = world.plan(true);
    ASSERT_NE(plan.find_pass(PassId::Post), nullptr);
    EXPECT_EQ(plan.passes.back().id, PassId::Post);
    EXPECT_EQ(world.plan(false).find_pass(PassId::Post), nullptr);
}

TEST(FramePlanner, TheBrightestDirectionalLightIsTheMainLight) {
    SmallWorld world;
    world.add_light(scene::LightType::Directional, 0.5f, glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0)));
    world.add_light(scene::LightType::Directional, 2.0f, glm::quat(1, 0, 0, 0)); // shines along -Z
    world.add_light(scene::LightType::Point, 100.0f, glm::quat(1, 0, 0, 0));
    const FramePlan plan = world.plan();
    EXPECT_FLOAT_EQ(plan.constants.main_light_direction.w, 1.0f);
    // The direction *towards* the light: +Z for a light shining along -Z.
    EXPECT_NEAR(plan.constants.main_light_direction.z, 1.0f, 1e-5f);
    EXPECT_NEAR(plan.constants.main_light_color.r, 2.0f, 1e-5f);
}

TEST(FramePlanner, NoDirectionalLightMeansNoMainLight) {
    SmallWorld world;
    world.add_light(scene::LightType::Point, 1.0f, glm::quat(1, 0, 0, 0));
    EXPECT_EQ(world.plan().constants.main_light_direction.w, 0.0f);
}

TEST(FramePlanner, AskingForDeferredSaysWhyItDrewForward) {
    SmallWorld world;
    const FramePlan plan = world.plan(false, RenderingPath::Deferred);
    EXPECT_EQ(plan.path, RenderingPath::Forward);
    EXPECT_FALSE(plan.path_fallback_reason.empty());
}

TEST(FramePlanner, ACameraWithoutComponentsIsAClearError) {
    SmallWorld world;
    world.registry.remove<scene::Camera>(world.camera);
    EXPECT_THROW(world.plan(), Error);
}

TEST(FramePlanner, AMaterialNotInTheTableIsAClearError) {
    SmallWorld world;
    world.add_object(0, scene::MaterialHandle{3}, glm::vec3(0));
    try {
        world.plan();
        FAIL();
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("material 3"), std::string::npos) << error.what();
    }
}

} // namespace
} // namespace engine::render
