// validate_plan without a device: every plan the planner makes of the built-in scenes passes (each
// tier and path, both lighting modes, shadows on, deferred reflections "no support", probe
// captures, the frame debugger's cuts, a shown probe map); then one bad index at a time, each
// refused with a message naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/render/frame_debugger.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/render/quality_tiers.hpp"
#include "engine/render/validate_plan.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform_system.hpp"
#include "planner_world.hpp"
#include "test_scenes.hpp"
#include "tests/support/expect_error.hpp"

namespace engine::render {
namespace {

PlanLimits limits_for(const geometry::MeshLibrary& meshes) {
    return PlanLimits{.meshes = static_cast<std::uint32_t>(meshes.size())};
}

std::size_t event_count(const FramePlan& plan) {
    std::size_t events = 0;
    for (const PassPlan& pass : plan.passes) events += pass.draws.size();
    return events;
}

// Every built-in scene (tests/support/test_scenes.hpp: the stored files and the scenes the game
// makes in code, made here) as the demo plans it, in every combination of settings that changes what
// the plan holds. validate_plan must not refuse any of them.
TEST(ValidatePlan, EveryPlanOfTheBuiltInScenesPasses) {
    std::size_t plans = 0;
    for (const std::string& name : testing::builtin_scene_names()) {
        SCOPED_TRACE(name);
        const std::unique_ptr<testing::TestScene> world = testing::open_test_scene(name);
        scene::update_world_transforms(world->registry);
        const PlanLimits limits = limits_for(world->meshes);
        FramePlanner planner;
        FramePlan plan;
        const auto plan_and_check = [&](const PlanRequest& request) {
            planner.plan(world->registry, world->materials, world->meshes, request, plan);
            EXPECT_NO_THROW(validate_plan(plan, limits)) << path_name(plan.path) << " tier " << plan.tier;
            ++plans;
        };
        QualitySettings quality{DeviceCaps{}};
        for (const int tier : {1, 2, 3}) {
            quality.emulate(tier);
            for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
                for (const ShadowSwitch shadows : {ShadowSwitch::Scene, ShadowSwitch::On}) {
                    for (const LightingMode lighting : {LightingMode::Volumes, LightingMode::Tiled}) {
                        ViewOverrides overrides;
                        overrides.path = path;
                        overrides.shadows = shadows;
                        overrides.lighting = lighting;
                        PlanRequest request;
                        request.camera = world->camera;
                        request.environment = world->environment;
                        request.view = resolve_view_settings(quality, world->registry.get<scene::Camera>(world->camera),
                                                             overrides);
                        plan_and_check(request);
                        request.view.deferred_reflections = DeferredReflections::NoSupport;
                        plan_and_check(request);
                        request.view.shown_probe = 0;
                        request.view.shown_probe_mip = 3;
                        plan_and_check(request);
                    }
                }
            }
        }
        // A probe capture's face: forward, HDR, no probes sampled.
        PlanRequest capture;
        capture.aspect = 1.0f;
        capture.environment = world->environment;
        capture.view =
            capture_view_settings(resolve_view_settings(quality, world->registry.get<scene::Camera>(world->camera)));
        for (std::uint32_t face = 0; face < kCubeFaces; ++face) {
            capture.capture = PlanRequest::Capture{glm::vec3(0.0f, 1.0f, 0.0f), face};
            plan_and_check(capture);
        }
    }
    EXPECT_GT(plans, 800u);
}

// The frame debugger's cut at every event of a deferred frame with shadows (and of a forward
// one): a cut inside a shadow map or the screen-space shadows shows that map. At tier 2 too,
// whose plans have no screen-space shadows.
TEST(ValidatePlan, EveryFrameDebuggerCutPasses) {
    for (const char* name : {"shadows", "spotlights", "reflections"}) {
        SCOPED_TRACE(name);
        const std::unique_ptr<testing::TestScene> world = testing::open_test_scene(name);
        scene::update_world_transforms(world->registry);
        for (const auto& [path, tier] : {std::pair{RenderingPath::Deferred, 3}, std::pair{RenderingPath::Forward, 3},
                                         std::pair{RenderingPath::Deferred, 2}, std::pair{RenderingPath::Forward, 2}}) {
            SCOPED_TRACE(tier);
            QualitySettings quality{DeviceCaps{}};
            quality.emulate(tier);
            ViewOverrides overrides;
            overrides.path = path;
            overrides.shadows = ShadowSwitch::On;
            PlanRequest request;
            request.camera = world->camera;
            request.environment = world->environment;
            request.view = resolve_view_settings(quality, world->registry.get<scene::Camera>(world->camera), overrides);
            const FramePlan plan = plan_frame(world->registry, world->materials, world->meshes, request);
            const std::size_t events = event_count(plan);
            ASSERT_GT(events, 0u);
            bool showed_a_map = false;
            for (std::size_t event = 0; event < events; ++event) {
                const FramePlan cut = plan_until_event(plan, event);
                showed_a_map = showed_a_map || cut.shown_map.kind != ShownMap::Kind::None;
                ASSERT_NO_THROW(validate_plan(cut, limits_for(world->meshes))) << "event " << event;
            }
            EXPECT_TRUE(showed_a_map);
        }
    }
}

// The plans the bad cases start from, each valid: a small world with every kind of draw
// (shadowed and unshadowed lights of each kind, stencil-marked volumes, probe boxes, dynamic
// batches, forward additive draws, screen-space shadows).
enum class Base { Deferred, Forward, Tiled };

struct Fixture {
    PlannerWorld world;
    FramePlan deferred, forward, tiled;

    Fixture() {
        for (int i = 0; i < 6; ++i) world.add_object(glm::vec3(float(i) - 2.5f, 0.0f, 0.0f));
        world.add_light(scene::LightType::Directional, glm::vec3(0), 5.0f, scene::ShadowMode::Soft);
        world.add_light(scene::LightType::Directional, glm::vec3(0));
        world.add_light(scene::LightType::Point, glm::vec3(1, 0, -2), 3.0f);
        world.add_light(scene::LightType::Point, glm::vec3(-1, 0, -2), 3.0f);
        world.add_light(scene::LightType::Spot, glm::vec3(0, 3, 0), 8.0f, scene::ShadowMode::Hard);
        for (const float size : {4.0f, 12.0f}) {
            const ecs::Entity e = world.registry.create();
            world.registry.emplace<scene::Transform>(e, scene::Transform{glm::vec3(0)});
            scene::ReflectionProbe probe;
            probe.box_size = glm::vec3(size);
            world.registry.emplace<scene::ReflectionProbe>(e, probe);
        }
        const ecs::Entity decal = world.registry.create();
        world.registry.emplace<scene::Transform>(decal, scene::Transform{glm::vec3(0), {}, glm::vec3(3.0f)});
        world.registry.emplace<scene::Decal>(decal);
        const BatchingSettings dynamic{.dynamic_batching = true, .instancing = false};
        deferred = world.plan(RenderingPath::Deferred, false, dynamic);
        forward = world.plan(RenderingPath::Forward, false, dynamic);
        world.lighting = LightingMode::Tiled;
        tiled = world.plan(RenderingPath::Deferred);
    }
    const FramePlan& base(Base which) const {
        return which == Base::Deferred ? deferred : which == Base::Forward ? forward : tiled;
    }
};

const Fixture& fixture() {
    static const Fixture made;
    return made;
}

PassPlan& pass_of(FramePlan& plan, PassId id) {
    for (PassPlan& pass : plan.passes) {
        if (pass.id == id && !pass.draws.empty()) return pass;
    }
    throw std::logic_error("the fixture plan has no " + std::string(pass_name(id)) + " draws");
}

DrawCommand& draw_of(FramePlan& plan, PassId id, const std::function<bool(const DrawCommand&)>& which) {
    for (PassPlan& pass : plan.passes) {
        if (pass.id != id) continue;
        for (DrawCommand& draw : pass.draws) {
            if (which(draw)) return draw;
        }
    }
    throw std::logic_error("the fixture plan has no such " + std::string(pass_name(id)) + " draw");
}

DrawCommand& first_draw(FramePlan& plan, PassId id) { return pass_of(plan, id).draws.front(); }

std::uint32_t first_depth_view(const FramePlan& plan) {
    for (std::uint32_t v = 1; v < plan.views.size(); ++v) {
        if (plan.views[v].kind == ViewKind::Depth) return v;
    }
    throw std::logic_error("the fixture plan has no depth view");
}

std::uint32_t light_of_kind(const FramePlan& plan, LightKind kind, bool shadowed) {
    for (std::uint32_t i = 0; i < plan.lights.size(); ++i) {
        if (plan.light_info[i].kind == kind && (plan.lights[i].shadow != kNoShadow) == shadowed) return i;
    }
    throw std::logic_error("the fixture plan has no such light");
}

ObjectGpu& object_of(FramePlan& plan, const DrawCommand& draw, std::uint32_t instance = 0) {
    return plan.objects[plan.instances[draw.first_instance + instance]];
}

bool is_shadowed(const DrawCommand& draw) { return draw.shadowed; }
bool is_shadowed_spot(const DrawCommand& draw) { return draw.shadowed && draw.mesh == kLightPyramid; }
bool is_unshadowed_volume(const DrawCommand& draw) { return !draw.shadowed && draw.mesh == kLightSphere; }
bool is_probe_box(const DrawCommand& draw) { return draw.mesh == kUnitCube; }
bool is_batch(const DrawCommand& draw) { return draw.mesh == kDynamicBatch; }
bool has_light(const DrawCommand& draw) { return draw.light != kNoLight; }

struct BadPlan {
    const char* name;
    Base base;
    std::function<void(FramePlan&, PlanLimits&)> spoil;
    const char* message; // what the error must say
};

std::ostream& operator<<(std::ostream& out, const BadPlan& bad) { return out << bad.name; }

class ValidatePlanRefuses : public ::testing::TestWithParam<BadPlan> {};

TEST_P(ValidatePlanRefuses, TheBadIndexNamingIt) {
    const BadPlan& bad = GetParam();
    FramePlan plan = fixture().base(bad.base);
    PlanLimits limits = limits_for(fixture().world.meshes);
    ASSERT_NO_THROW(validate_plan(plan, limits)) << "the fixture plan itself";
    bad.spoil(plan, limits);
    testing::expect_error_containing([&] { validate_plan(plan, limits); }, bad.message);
    testing::expect_error_containing([&] { validate_plan(plan, limits); }, "frame plan: ");
}

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

const BadPlan kBadPlans[] = {
    // Views.
    {"NoViews", Base::Forward, [](FramePlan& p, PlanLimits&) { p.views.clear(); }, "the plan has 0 views (1 to 32"},
    {"TooManyViews", Base::Deferred, [](FramePlan& p, PlanLimits&) { p.views.resize(kMaxViews + 1, p.views.back()); },
     "the plan has 33 views"},
    {"CameraIsADepthView", Base::Forward, [](FramePlan& p, PlanLimits&) { p.views[0].kind = ViewKind::Depth; },
     "views[0] is a depth view"},
    {"PassViewPastTheViews", Base::Forward, [](FramePlan& p, PlanLimits&) { p.passes.back().view = 40; },
     "names view 40 of "},
    {"DepthViewDrawsACameraPass", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { pass_of(p, PassId::GBuffer).view = first_depth_view(p); },
     "depth views draw only shadow casters"},
    {"DepthViewWithoutTexels", Base::Deferred, [](FramePlan& p, PlanLimits&) { p.views[first_depth_view(p)].size = 0; },
     "has a 0 texel map"},
    {"DepthViewLargerThanTheDevice", Base::Deferred,
     [](FramePlan& p, PlanLimits& limits) { limits.max_image_size = p.views[first_depth_view(p)].size - 1; },
     "texel map (1 to "},
    {"DepthViewLayerPastTheDevice", Base::Deferred,
     [](FramePlan& p, PlanLimits& limits) {
         limits.max_image_layers = 2;
         p.views[first_depth_view(p)].layer = 2;
     },
     "draws into layer 2 of map"},
    {"ViewsOfOneMapWithTwoSizes", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.views[first_depth_view(p) + 1].size /= 2; }, "of map 256 have sizes"},
    {"ShadowViewOfAMissingLight", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.views[first_depth_view(p)].light = 99; }, "shadow view of light 99 of 5"},
    // Instances and draws.
    {"InstanceOfAMissingObject", Base::Forward,
     [](FramePlan& p, PlanLimits&) { p.instances[0] = static_cast<std::uint32_t>(p.objects.size()); },
     "instance 0 names object"},
    {"MeshNotUploaded", Base::Forward, [](FramePlan&, PlanLimits& limits) { limits.meshes = 0; },
     "mesh 0, but 0 meshes are uploaded"},
    {"NoMesh", Base::Deferred, [](FramePlan& p, PlanLimits&) { first_draw(p, PassId::GBuffer).mesh = kNoMesh; },
     "mesh 4294967295"},
    {"GBufferMaterialPastTheTable", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { first_draw(p, PassId::GBuffer).material = 9; }, "material 9 of 2"},
    {"ShadowCasterMaterialPastTheTable", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { first_draw(p, PassId::Shadows).material = 9; }, "pass shadows"},
    {"InstancesPastTheArray", Base::Forward,
     [](FramePlan& p, PlanLimits&) {
         first_draw(p, PassId::ForwardBase).first_instance = static_cast<std::uint32_t>(p.instances.size());
     },
     "instances "},
    {"ObjectMaterialPastTheTable", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         object_of(p, first_draw(p, PassId::GBuffer)).material = 5 | kObjectReceivesNoShadows;
     },
     "has material 5 of 2"},
    {"ObjectProbePastTheProbes", Base::Forward,
     [](FramePlan& p, PlanLimits&) { object_of(p, first_draw(p, PassId::ForwardBase)).probe[1] = 2; },
     "samples probe 2 of 2"},
    {"AddLightPastTheLights", Base::Forward,
     [](FramePlan& p, PlanLimits&) { draw_of(p, PassId::ForwardAdd, has_light).light = 50; }, "light 50 of 5"},
    {"BatchIndicesPastTheArray", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         draw_of(p, PassId::GBuffer, is_batch).first_index = static_cast<std::uint32_t>(p.batched_indices.size());
     },
     "dynamic batch indices"},
    {"BatchIndexPastTheVertices", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         p.batched_indices[draw_of(p, PassId::GBuffer, is_batch).first_index] =
             static_cast<std::uint32_t>(p.batched_vertices.size());
     },
     "reaches vertex"},
    {"ScreenShadowWithoutALight", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { first_draw(p, PassId::ScreenShadows).light = kNoLight; }, "names no light"},
    {"ScreenShadowOfAnUnshadowedLight", Base::Forward,
     [](FramePlan& p, PlanLimits&) {
         first_draw(p, PassId::ScreenShadows).light = light_of_kind(p, LightKind::Directional, false);
     },
     "casts no shadow to draw"},
    // Light volumes and the tiled dispatch (FramePlan::volume_lights).
    {"VolumeLightsTooShort", Base::Deferred, [](FramePlan& p, PlanLimits&) { p.volume_lights.pop_back(); },
     "volume lights "},
    {"VolumeLightPastTheLights", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         p.volume_lights[draw_of(p, PassId::Lights, is_unshadowed_volume).first_volume_light] = 99;
     },
     "shades light 99 of 5"},
    {"VolumeObjectNamesAMissingLight", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { object_of(p, draw_of(p, PassId::Lights, is_unshadowed_volume)).material = 7; },
     "object names light 7 of 5"},
    {"VolumeObjectAndVolumeLightsDisagree", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         const DrawCommand& draw = draw_of(p, PassId::Lights, is_unshadowed_volume);
         std::uint32_t& light = p.volume_lights[draw.first_volume_light];
         light = (light + 1) % static_cast<std::uint32_t>(p.lights.size());
     },
     "but volume_lights names light"},
    {"TiledObjectAndVolumeLightsDisagree", Base::Tiled,
     [](FramePlan& p, PlanLimits&) {
         ObjectGpu& object = object_of(p, first_draw(p, PassId::LightTiles), 1);
         object.material = (object.material + 1) % static_cast<std::uint32_t>(p.lights.size());
     },
     "pass lightTiles"},
    {"ShadowedVolumeNamesAnotherLight", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         DrawCommand& draw = draw_of(p, PassId::Lights, is_shadowed);
         draw.light = (draw.light + 1) % static_cast<std::uint32_t>(p.lights.size());
     },
     "a shadowed light volume of light"},
    {"ShadowedVolumeOfAnUnshadowedLight", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         const std::uint32_t light = draw_of(p, PassId::Lights, is_shadowed_spot).light;
         p.lights[light].shadow = kNoShadow;
         p.lights[light].screen_layer = kNoShadow;
         p.light_info[light].shadow_kernel = 0;
     },
     "which has no shadow"},
    // Probe boxes (DrawCommand::probe).
    {"ProbeBoxPastTheProbes", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { draw_of(p, PassId::Reflections, is_probe_box).probe = 9; }, "names probe 9 of 2"},
    {"ProbeBoxWithoutAProbe", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { draw_of(p, PassId::Reflections, is_probe_box).probe = kNoProbe; },
     "names no probe"},
    {"ProbeBoxObjectNamesAnotherProbe", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         ObjectGpu& object = object_of(p, draw_of(p, PassId::Reflections, is_probe_box));
         object.material = 1 - object.material;
     },
     "but the draw names probe"},
    // Decal boxes (DrawCommand::decal).
    {"DecalPastTheDecals", Base::Deferred, [](FramePlan& p, PlanLimits&) { first_draw(p, PassId::Decals).decal = 4; },
     "names decal 4 of 1"},
    {"DecalWithoutADecal", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { first_draw(p, PassId::Decals).decal = kNoDecal; }, "names decal none of 1"},
    {"DecalNotACube", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { first_draw(p, PassId::Decals).mesh = kLightSphere; },
     "a decal is drawn as the unit cube, not light sphere"},
    {"DecalMaterialPastTheMaterials", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { first_draw(p, PassId::Decals).material = 99; }, "material 99 of"},
    // Lights and their CPU records (FramePlan::light_info).
    {"LightInfoMissing", Base::Forward, [](FramePlan& p, PlanLimits&) { p.light_info.pop_back(); },
     "light_info has 4 entries for 5 lights"},
    {"LightInfoOfAnotherKind", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.light_info[light_of_kind(p, LightKind::Point, false)].kind = LightKind::Spot; },
     "is a spot light in light_info, but its LightGpu::color_type.w is 1 (point)"},
    {"KernelOfAnUnshadowedLight", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.light_info[light_of_kind(p, LightKind::Point, false)].shadow_kernel = 3; },
     "has no shadow, but light_info gives it shadow kernel 3"},
    {"KernelNotOneThreeOrFive", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.light_info[light_of_kind(p, LightKind::Spot, true)].shadow_kernel = 4; },
     "shadow kernel 4 in light_info (1, 3 or 5)"},
    {"KernelUnlikeTheShadowsFilter", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.light_info[light_of_kind(p, LightKind::Spot, true)].shadow_kernel = 5; },
     "but its ShadowGpu::filter.y is 1"},
    {"LightShadowPastTheShadows", Base::Forward,
     [](FramePlan& p, PlanLimits&) { p.lights[light_of_kind(p, LightKind::Spot, true)].shadow = 9; },
     "names shadow 9 of 2"},
    {"ScreenLayerPastTheLayers", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.lights[light_of_kind(p, LightKind::Directional, true)].screen_layer = 4; },
     "screen-space shadow layer 4 (0 to 3)"},
    {"ScreenLayerOfASpotLight", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.lights[light_of_kind(p, LightKind::Spot, true)].screen_layer = 1; },
     "(directional lights only)"},
    {"MainLightShadowPastTheShadows", Base::Forward,
     [](FramePlan& p, PlanLimits&) { p.constants.main_light_shadow = glm::vec4(1.0f, 2.0f, 0.0f, 0.0f); },
     "main_light_shadow names shadow 2 of 2"},
    {"MainLightScreenLayerPastTheLayers", Base::Forward,
     [](FramePlan& p, PlanLimits&) { p.constants.main_light_shadow = glm::vec4(9.0f, 0.0f, 0.0f, 0.0f); },
     "main_light_shadow names screen-space shadow layer 8"},
    {"ScreenLayersWithoutScreenSpaceShadows", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.screen_space_shadows = false; }, "but the plan has no screen-space shadows"},
    {"MainLightKernelNotItsShadows", Base::Forward, [](FramePlan& p, PlanLimits&) { p.main_light_shadow_kernel = 7; },
     "main_light_shadow_kernel is 7"},
    {"MainLightKernelWithoutAShadow", Base::Forward,
     [](FramePlan& p, PlanLimits&) {
         p.constants.main_light_shadow = glm::vec4(0.0f);
         p.main_light_shadow_kernel = 3;
     },
     "main_light_shadow_kernel is 3, but FrameConstants::main_light_shadow gives the main light's shadow kernel 0"},
    // Probes, the shown map, the BRDF.
    {"ProbeMapPastTheSlots", Base::Deferred,
     [](FramePlan& p, PlanLimits&) { p.probes[1].position_map.w = float(kEnvironmentMaps); },
     "probe 1 names environment map 16"},
    {"ProbeMapNotANumber", Base::Deferred, [](FramePlan& p, PlanLimits&) { p.probes[0].position_map.w = kNan; },
     "probe 0 names environment map nan"},
    {"ShownEnvironmentMapPastTheSlots", Base::Forward,
     [](FramePlan& p, PlanLimits&) {
         p.shown_map = {ShownMap::Kind::EnvironmentMap, 20, 0};
     },
     "shows environment map 20 of 16"},
    {"ShownEnvironmentMipPastTheChain", Base::Forward,
     [](FramePlan& p, PlanLimits&) {
         p.shown_map = {ShownMap::Kind::EnvironmentMap, 1, kProbeMipSteps + 1};
     },
     "shows mip 7"},
    {"ShownDepthViewThatIsNot", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         p.shown_map = {ShownMap::Kind::DepthView, 0, 0};
     },
     "shows view 0's depth map, but it is not a depth view"},
    {"ShownScreenShadowLayerPastTheLayers", Base::Deferred,
     [](FramePlan& p, PlanLimits&) {
         p.shown_map = {ShownMap::Kind::ScreenShadows, 1, 0};
     },
     "shows screen-space shadow layer 1 of 1"},
    {"BrdfZero", Base::Forward, [](FramePlan& p, PlanLimits&) { p.brdf = 0; }, "BRDF0 (1, 2 or 3)"},
    {"BrdfFour", Base::Deferred, [](FramePlan& p, PlanLimits&) { p.brdf = 4; }, "BRDF4 (1, 2 or 3)"},
};

INSTANTIATE_TEST_SUITE_P(EachBadIndex, ValidatePlanRefuses, ::testing::ValuesIn(kBadPlans),
                         [](const ::testing::TestParamInfo<BadPlan>& info) { return std::string(info.param.name); });

// The fixture really has what the bad cases spoil (so none of them passes by finding nothing).
TEST(ValidatePlan, TheFixturePlansHoldEveryKindOfDraw) {
    const Fixture& f = fixture();
    EXPECT_GT(f.deferred.views.size(), 1u);
    EXPECT_NE(f.deferred.find_pass(PassId::LightStencil), nullptr);
    EXPECT_NE(f.deferred.find_pass(PassId::ScreenShadows), nullptr);
    EXPECT_NE(f.tiled.find_pass(PassId::LightTiles), nullptr);
    EXPECT_NE(f.forward.find_pass(PassId::ForwardAdd), nullptr);
    EXPECT_EQ(f.deferred.probes.size(), 2u);
    EXPECT_EQ(f.deferred.lights.size(), 5u);
    EXPECT_EQ(f.deferred.shadows.size(), 2u);
    EXPECT_GT(f.deferred.batched_indices.size(), 0u);
    EXPECT_EQ(f.deferred.decals.size(), 1u);
}

} // namespace
} // namespace engine::render
