// Which lights cast shadows and what the planner makes of them, without a device: the switch and
// the tier's quality, each light kind's views and maps, the view budget, the passes shadows add
// (screen-space shadows, the camera's depth pass) and the lights drawn one a batch.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/render/quality_tiers.hpp"
#include "engine/render/shadow_plan.hpp"
#include "engine/render/validate_plan.hpp"
#include "planner_world.hpp"

namespace engine::render {
namespace {

using scene::LightType;
using scene::ShadowMode;

std::size_t draws_in(const FramePlan& plan, PassId id) {
    std::size_t n = 0;
    for (const PassPlan& pass : plan.passes) n += pass.id == id ? pass.draws.size() : 0;
    return n;
}

TEST(ShadowPlan, TheSwitchAndTheQualityDecideEachLightsShadows) {
    ShadowSettings settings;
    EXPECT_EQ(effective_shadow_mode(ShadowMode::Soft, settings), ShadowMode::Soft);
    EXPECT_EQ(effective_shadow_mode(ShadowMode::None, settings), ShadowMode::None);
    settings.lights = ShadowSwitch::On;
    EXPECT_EQ(effective_shadow_mode(ShadowMode::None, settings), ShadowMode::Soft);
    settings.quality = ShadowQuality::HardOnly;
    EXPECT_EQ(effective_shadow_mode(ShadowMode::None, settings), ShadowMode::Hard);
    EXPECT_EQ(effective_shadow_mode(ShadowMode::Hard, settings), ShadowMode::Hard);
    settings.quality = ShadowQuality::Disable;
    EXPECT_EQ(effective_shadow_mode(ShadowMode::Soft, settings), ShadowMode::None);
    settings = {};
    settings.lights = ShadowSwitch::Off;
    EXPECT_EQ(effective_shadow_mode(ShadowMode::Hard, settings), ShadowMode::None);
    EXPECT_EQ(shadow_switch_from_name("on"), ShadowSwitch::On);
    EXPECT_EQ(shadow_switch_from_name("sometimes"), std::nullopt);
}

TEST(ShadowPlan, EachLightKindGetsItsViewsAndItsLayersOfItsKindsMap) {
    PlannerWorld world;
    world.add_object(glm::vec3(0.0f));
    world.add_light(LightType::Directional, glm::vec3(0.0f), 5.0f, ShadowMode::Soft);
    world.add_light(LightType::Spot, glm::vec3(0.0f, 3.0f, 0.0f), 8.0f, ShadowMode::Hard);
    world.add_light(LightType::Point, glm::vec3(1.0f, 1.0f, 1.0f), 6.0f, ShadowMode::Hard);
    world.add_light(LightType::Point, glm::vec3(-1.0f, 1.0f, 1.0f), 6.0f, ShadowMode::None);
    ShadowSettings settings;
    settings.cascades = 2;
    const FramePlan plan = world.plan(RenderingPath::Deferred, false, {}, {}, settings);
    ASSERT_EQ(plan.shadows.size(), 3u);
    EXPECT_EQ(plan.stats.shadowed_lights, 3u);
    EXPECT_EQ(plan.views.size(), 1u + 2u + 1u + 6u);
    EXPECT_EQ(plan.shadow_map_layers, (std::array<std::uint32_t, 3>{2, 1, 6}));
    EXPECT_EQ(plan.shadow_map_size, (std::array<std::uint32_t, 3>{2048, 1024, 512}));
    std::size_t distance_views = 0;
    for (std::size_t v = 1; v < plan.views.size(); ++v) {
        const ViewPlan& view = plan.views[v];
        EXPECT_EQ(view.kind, ViewKind::Depth);
        EXPECT_GE(view.map, kShadowMapIds);
        const auto kind = static_cast<ShadowMapKind>(view.map - kShadowMapIds);
        EXPECT_EQ(view.orthographic, kind == ShadowMapKind::Cascades) << v;
        EXPECT_EQ(view.stores_distance, kind == ShadowMapKind::Point) << v;
        EXPECT_GT(view.constants.depth_params.x, 0.0f) << "casters move in by the normal bias";
        distance_views += view.stores_distance;
    }
    EXPECT_EQ(distance_views, 6u);
    // Lights name their shadows; the directional one has the one screen-space layer.
    std::size_t shadowed = 0, screen = 0;
    for (const LightGpu& light : plan.lights) {
        shadowed += light.shadow != kNoShadow;
        screen += light.screen_layer != kNoShadow;
        if (light.color_type.w == 0.0f) {
            EXPECT_EQ(light.screen_layer, 0u);
        }
    }
    EXPECT_EQ(shadowed, 3u);
    EXPECT_EQ(screen, 1u);
    EXPECT_EQ(plan.constants.main_light_shadow.x, 1.0f) << "the main light reads screen layer 0";
    // Soft: the tier's tent; hard: one tap.
    const auto soft =
        std::count_if(plan.shadows.begin(), plan.shadows.end(), [](const ShadowGpu& s) { return s.filter.y == 5.0f; });
    EXPECT_EQ(soft, 1);
}

TEST(ShadowPlan, LightsThatDoNotFitTheViewsAreDrawnWithoutShadowsAndCounted) {
    PlannerWorld world;
    world.add_object(glm::vec3(0.0f));
    for (int i = 0; i < 6; ++i)
        world.add_light(LightType::Point, glm::vec3(float(i) - 2.5f, 0.0f, 1.0f), 4.0f, ShadowMode::Hard);
    const FramePlan plan = world.plan(RenderingPath::Deferred);
    EXPECT_EQ(plan.stats.shadowed_lights, 5u) << "5 x 6 faces fill the 31 depth views";
    EXPECT_EQ(plan.stats.shadows_dropped, 1u);
    EXPECT_EQ(plan.views.size(), 31u);
}

TEST(ShadowPlan, ShadowedLightsAreBatchesOfTheirOwnUnshadowedOnesStillShareOne) {
    PlannerWorld world;
    world.add_object(glm::vec3(0.0f));
    world.add_light(LightType::Point, glm::vec3(0.5f, 0.0f, 1.0f), 3.0f, ShadowMode::Hard);
    world.add_light(LightType::Point, glm::vec3(-0.5f, 0.0f, 1.0f), 3.0f, ShadowMode::Hard);
    world.add_light(LightType::Point, glm::vec3(0.0f, 0.5f, 1.0f), 3.0f);
    world.add_light(LightType::Point, glm::vec3(0.0f, -0.5f, 1.0f), 3.0f);
    const FramePlan plan = world.plan(RenderingPath::Deferred);
    std::size_t shadowed = 0, shared = 0;
    for (const PassPlan& pass : plan.passes) {
        if (pass.id != PassId::Lights) continue;
        for (const DrawCommand& draw : pass.draws) {
            if (draw.shadowed) {
                ++shadowed;
                EXPECT_EQ(draw.instance_count, 1u);
                const std::uint32_t light = plan.objects[plan.instances[draw.first_instance]].material;
                EXPECT_NE(plan.lights[light].shadow, kNoShadow);
            } else {
                shared += draw.instance_count;
            }
        }
    }
    EXPECT_EQ(shadowed, 2u);
    EXPECT_EQ(shared, 2u);
}

// Screen-space shadows read the camera's depth, which needs every opaque object in it: the forward
// path draws a depth pre-pass of its opaque and cutout objects, the deferred path a depth pass of
// its forward-only opaque objects right after the G-buffer, their forward draws exactly.
TEST(ShadowPlan, ADirectionalShadowAddsTheDepthItsScreenSpacePassReads) {
    PlannerWorld world;
    scene::Material forward_only;
    forward_only.supports_deferred = false;
    const scene::MaterialHandle forward_material = world.materials.add(forward_only);
    scene::Material fade;
    fade.mode = scene::RenderingMode::Fade;
    const scene::MaterialHandle fade_material = world.materials.add(fade);
    world.add_object(glm::vec3(-2.0f, 0.0f, 0.0f));
    world.add_object(glm::vec3(0.0f), forward_material);
    world.add_object(glm::vec3(2.0f, 0.0f, 0.0f), fade_material);
    world.add_light(LightType::Directional, glm::vec3(0.0f), 5.0f, ShadowMode::Soft);

    const FramePlan deferred = world.plan(RenderingPath::Deferred);
    ASSERT_GE(deferred.passes.size(), 3u);
    const auto gbuffer = std::find_if(deferred.passes.begin(), deferred.passes.end(),
                                      [](const PassPlan& p) { return p.id == PassId::GBuffer; });
    ASSERT_NE(gbuffer, deferred.passes.end());
    ASSERT_EQ((gbuffer + 1)->id, PassId::Depth);
    EXPECT_EQ((gbuffer + 2)->id, PassId::ScreenShadows);
    const PassPlan* forward_opaque = deferred.find_pass(PassId::ForwardOpaque);
    ASSERT_NE(forward_opaque, nullptr);
    ASSERT_EQ((gbuffer + 1)->draws.size(), 1u);
    EXPECT_EQ((gbuffer + 1)->draws[0].first_instance, forward_opaque->draws[0].first_instance);
    EXPECT_EQ((gbuffer + 1)->draws[0].material, forward_material.id);

    const FramePlan forward = world.plan(RenderingPath::Forward);
    const PassPlan* depth = forward.find_pass(PassId::Depth);
    ASSERT_NE(depth, nullptr);
    std::size_t objects = 0;
    for (const DrawCommand& draw : depth->draws) objects += draw.batched_objects;
    EXPECT_EQ(objects, 2u) << "the opaque objects, not the fade one";
    EXPECT_EQ(draws_in(forward, PassId::ScreenShadows), 1u);
    const auto order = [&](PassId id) {
        return std::find_if(forward.passes.begin(), forward.passes.end(),
                            [&](const PassPlan& p) { return p.id == id; }) -
               forward.passes.begin();
    };
    EXPECT_LT(order(PassId::Depth), order(PassId::ScreenShadows));
    EXPECT_LT(order(PassId::ScreenShadows), order(PassId::ForwardBase));

    // Without a shadowed directional light neither pass exists.
    ShadowSettings off;
    off.lights = ShadowSwitch::Off;
    const FramePlan unshadowed = world.plan(RenderingPath::Forward, false, {}, {}, off);
    EXPECT_EQ(unshadowed.find_pass(PassId::Depth), nullptr);
    EXPECT_EQ(unshadowed.find_pass(PassId::ScreenShadows), nullptr);
}

// The tiers' "prefer 32-bit shadow maps": off at every tier (Unity's default), so the maps are
// 16-bit; a tier that turns it on plans 32-bit maps.
TEST(ShadowPlan, ShadowMapsAre16BitUnlessTheTierPrefers32) {
    PlannerWorld world;
    world.add_object(glm::vec3(0.0f));
    world.add_light(LightType::Directional, glm::vec3(0.0f), 5.0f, ShadowMode::Hard);
    QualitySettings quality({.device_class = DeviceCaps::Class::Cpu});
    for (const int tier : {1, 2, 3}) {
        EXPECT_FALSE(default_tier_settings(tier).prefer_32bit_shadow_maps) << "tier " << tier;
        quality.emulate(tier);
        const ViewSettings view = resolve_view_settings(quality, scene::Camera{});
        EXPECT_FALSE(view.shadows.prefer_32bit_maps) << "tier " << tier;
        EXPECT_FALSE(world.plan(RenderingPath::Deferred, false, {}, {}, view.shadows).shadow_maps_32bit);
    }
    quality.tier(3).prefer_32bit_shadow_maps = true;
    quality.emulate(3);
    const ViewSettings view = resolve_view_settings(quality, scene::Camera{});
    EXPECT_TRUE(view.shadows.prefer_32bit_maps);
    EXPECT_TRUE(world.plan(RenderingPath::Forward, false, {}, {}, view.shadows).shadow_maps_32bit);
}

// The tier's "screen space shadows": tier 3 plans Unity's screen-space pass (and the depth it
// reads); tiers 1 and 2 plan neither, and the lighting samples the same cascades itself: the
// same lights shadowed, no screen layers, the main light's shadow and kernel still named.
TEST(ShadowPlan, BelowTier3TheLightingSamplesTheCascadesWithoutAScreenSpacePass) {
    EXPECT_FALSE(default_tier_settings(1).screen_space_shadows);
    EXPECT_FALSE(default_tier_settings(2).screen_space_shadows);
    EXPECT_TRUE(default_tier_settings(3).screen_space_shadows);
    PlannerWorld world;
    scene::Material forward_only;
    forward_only.supports_deferred = false;
    world.add_object(glm::vec3(-2.0f, 0.0f, 0.0f));
    world.add_object(glm::vec3(0.0f), world.materials.add(forward_only));
    world.add_light(LightType::Directional, glm::vec3(0.0f), 5.0f, ShadowMode::Soft);
    world.add_light(LightType::Directional, glm::vec3(0.0f), 5.0f, ShadowMode::Hard);
    QualitySettings quality({.device_class = DeviceCaps::Class::Cpu});
    for (const int tier : {1, 2, 3}) {
        quality.emulate(tier);
        const ViewSettings view = resolve_view_settings(quality, scene::Camera{});
        EXPECT_EQ(view.shadows.screen_space, tier == 3) << "tier " << tier;
        for (const RenderingPath path : {RenderingPath::Deferred, RenderingPath::Forward}) {
            const FramePlan plan = world.plan(path, false, {}, {}, view.shadows);
            const std::string where = "tier " + std::to_string(tier) + ", " + std::string(path_name(path));
            EXPECT_EQ(plan.screen_space_shadows, tier == 3) << where;
            EXPECT_EQ(plan.stats.shadowed_lights, 2u) << where;
            EXPECT_EQ(draws_in(plan, PassId::ScreenShadows), tier == 3 ? 2u : 0u) << where;
            EXPECT_EQ(plan.find_pass(PassId::Depth) != nullptr, tier == 3) << where << ": the depth only it reads";
            std::size_t layers = 0;
            for (const LightGpu& light : plan.lights) layers += light.screen_layer != kNoShadow;
            EXPECT_EQ(layers, tier == 3 ? 2u : 0u) << where;
            const glm::vec4 main = plan.constants.main_light_shadow;
            EXPECT_EQ(main.x, tier == 3 ? 1.0f : 0.0f) << where << ": a screen layer only with the pass";
            EXPECT_EQ(main.z, 1.0f) << where << ": the main light is shadowed either way";
            ASSERT_LT(static_cast<std::size_t>(main.y), plan.shadows.size());
            EXPECT_EQ(static_cast<float>(plan.main_light_shadow_kernel),
                      plan.shadows[static_cast<std::size_t>(main.y)].filter.y)
                << where;
            EXPECT_NO_THROW(validate_plan(plan, {.meshes = static_cast<std::uint32_t>(world.meshes.size())})) << where;
        }
    }
}

} // namespace
} // namespace engine::render

namespace engine::render {
namespace {

// Spot lights over a row of boxes, planned frame after frame by one planner (which remembers).
struct CachedSpots {
    PlannerWorld world;
    FramePlanner planner;
    std::vector<ecs::Entity> boxes, spots;
    CachedSpots() {
        for (int i = 0; i < 3; ++i) {
            const float x = float(i) * 6.0f - 6.0f;
            boxes.push_back(world.add_object(glm::vec3(x, 0.0f, 0.0f)));
            spots.push_back(world.add_light(LightType::Spot, glm::vec3(x, 3.0f, 0.0f), 6.0f, ShadowMode::Hard));
        }
        world.add_object(glm::vec3(0.0f, -1.5f, 0.0f)); // under the middle one
    }
    FramePlan plan() {
        scene::update_world_transforms(world.registry);
        PlanRequest request;
        request.camera = world.camera;
        request.view.path = RenderingPath::Deferred;
        FramePlan out;
        planner.plan(world.registry, world.materials, world.meshes, request, out);
        return out;
    }
    static std::vector<MapUpdate> updates(const FramePlan& plan) {
        std::vector<MapUpdate> out;
        for (std::size_t v = 1; v < plan.views.size(); ++v) out.push_back(plan.views[v].update);
        return out;
    }
};

TEST(ShadowMapCache, AStaticSpotSceneDrawsNoSpotMapOnItsSecondFrame) {
    CachedSpots scene;
    const FramePlan first = scene.plan();
    ASSERT_EQ(first.views.size(), 4u);
    EXPECT_EQ(CachedSpots::updates(first), std::vector<MapUpdate>(3, MapUpdate::First));
    const FramePlan second = scene.plan();
    EXPECT_EQ(CachedSpots::updates(second), std::vector<MapUpdate>(3, MapUpdate::Unchanged));
    // The cached views' draws stay in the plan (the backend draws them if it lost the maps) but
    // are not the frame's draw calls.
    std::size_t shadow_draws = 0;
    for (const PassPlan& pass : second.passes) shadow_draws += pass.id == PassId::Shadows ? pass.draws.size() : 0;
    EXPECT_GT(shadow_draws, 0u);
    EXPECT_EQ(second.draw_call_count(), first.draw_call_count() - shadow_draws);
}

TEST(ShadowMapCache, MovingOneCasterRedrawsOnlyTheMapsWhoseViewHoldsIt) {
    CachedSpots scene;
    scene.plan();
    scene.plan();
    // The right-hand box moves a little, inside its own spot's view only.
    scene.world.registry.get<scene::Transform>(scene.boxes[2]).position.y += 0.3f;
    const FramePlan moved = scene.plan();
    const std::vector<MapUpdate> updates = CachedSpots::updates(moved);
    ASSERT_EQ(updates.size(), 3u);
    std::size_t changed = 0;
    for (std::size_t v = 1; v < moved.views.size(); ++v) {
        const MapUpdate update = moved.views[v].update;
        // The moved box is renderable 2 (creation order): its view mask says which views hold it.
        const std::size_t box = std::find_if(moved.objects.begin(), moved.objects.begin() + 4,
                                             [](const ObjectGpu& o) { return o.model_rows[1].w > 0.1f; }) -
                                moved.objects.begin();
        const bool holds = (moved.view_masks.at(box) >> v) & 1u;
        EXPECT_EQ(update, holds ? MapUpdate::CastersChanged : MapUpdate::Unchanged) << "view " << v;
        changed += update == MapUpdate::CastersChanged;
    }
    EXPECT_GE(changed, 1u);
    EXPECT_LT(changed, 3u);
    // Turning a light redraws its map for that reason.
    scene.world.registry.get<scene::Transform>(scene.spots[0]).rotation =
        glm::angleAxis(glm::radians(-80.0f), glm::vec3(1, 0, 0));
    const std::vector<MapUpdate> turned = CachedSpots::updates(scene.plan());
    EXPECT_EQ(std::count(turned.begin(), turned.end(), MapUpdate::LightChanged), 1);
}

} // namespace
} // namespace engine::render
