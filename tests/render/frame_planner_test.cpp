// The planner end to end without a device: which passes a small world gets in each path, what
// goes where, and that the plan carries everything the backend needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "engine/core/error.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "planner_world.hpp"

namespace engine::render {
namespace {

std::vector<PassId> pass_ids(const FramePlan& plan) {
    std::vector<PassId> ids;
    for (const PassPlan& p : plan.passes) ids.push_back(p.id);
    return ids;
}

std::size_t draws_in(const FramePlan& plan, PassId id) {
    std::size_t n = 0;
    for (const PassPlan& p : plan.passes) n += p.id == id ? p.draws.size() : 0;
    return n;
}

using SmallWorld = PlannerWorld;

TEST(FramePlanner, ForwardPassesInOrder) {
    SmallWorld world;
    world.add_object(glm::vec3(1, 0, 0));
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    const FramePlan plan = world.plan(RenderingPath::Forward);
    EXPECT_EQ(pass_ids(plan), (std::vector<PassId>{PassId::ForwardBase, PassId::Skybox}));
    EXPECT_FLOAT_EQ(plan.constants.main_light_direction.w, 1.0f);
    EXPECT_EQ(world.plan(RenderingPath::Forward, true).passes.back().id, PassId::Post);
}

TEST(FramePlanner, DeferredPassesInOrderLdrAndHdr) {
    SmallWorld world;
    world.add_object(glm::vec3(1, 0, 0));
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    world.add_light(scene::LightType::Point, glm::vec3(1, 0, -2), 3.0f);
    const FramePlan ldr = world.plan(RenderingPath::Deferred);
    EXPECT_EQ(pass_ids(ldr),
              (std::vector<PassId>{PassId::GBuffer, PassId::Reflections, PassId::Lights, PassId::LightStencil,
                                   PassId::Lights, PassId::Final, PassId::Skybox}));
    const FramePlan hdr = world.plan(RenderingPath::Deferred, true);
    EXPECT_EQ(draws_in(hdr, PassId::Final), 0u); // HDR: no encoding, no final pass
    EXPECT_EQ(hdr.passes.back().id, PassId::Post);
}

// The fused layout: no sky draw in the reflections (no pass without boxes), the directional light
// of a batch of one is the LDR composite's (the final pass's draw, naming its light). HDR keeps the light in the lights
// (the backend draws it as the composite), and so do debug views, which show Unity's buffers.
TEST(FramePlanner, FusedLayoutGivesTheCompositeTheSkyAndTheDirectionalLight) {
    SmallWorld world;
    world.add_object(glm::vec3(1, 0, 0));
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    world.add_light(scene::LightType::Point, glm::vec3(1, 0, -2), 3.0f);
    world.deferred_passes = DeferredPasses::Fused;
    const FramePlan ldr = world.plan(RenderingPath::Deferred);
    EXPECT_EQ(ldr.deferred_passes, DeferredPasses::Fused);
    EXPECT_EQ(pass_ids(ldr), (std::vector<PassId>{PassId::GBuffer, PassId::LightStencil, PassId::Lights, PassId::Final,
                                                  PassId::Skybox}));
    const PassPlan* final_pass = ldr.find_pass(PassId::Final);
    ASSERT_EQ(final_pass->draws.size(), 1u);
    const DrawCommand& composite = final_pass->draws[0];
    ASSERT_NE(composite.light, kNoLight);
    EXPECT_EQ(ldr.light_info[composite.light].kind, LightKind::Directional);
    EXPECT_EQ(ldr.volume_lights[composite.first_volume_light], composite.light);
    EXPECT_EQ(draws_in(ldr, PassId::Lights), 1u); // the point light alone
    EXPECT_EQ(ldr.find_pass(PassId::Lights)->draws[0].mesh, kLightSphere);
    const FramePlan hdr = world.plan(RenderingPath::Deferred, true);
    EXPECT_EQ(pass_ids(hdr), (std::vector<PassId>{PassId::GBuffer, PassId::Lights, PassId::LightStencil, PassId::Lights,
                                                  PassId::Skybox, PassId::Post}));
    // Without a directional light the composite names none.
    SmallWorld points;
    points.add_object(glm::vec3(1, 0, 0));
    points.add_light(scene::LightType::Point, glm::vec3(1, 0, -2), 3.0f);
    points.deferred_passes = DeferredPasses::Fused;
    const FramePlan no_directional = points.plan(RenderingPath::Deferred);
    ASSERT_NE(no_directional.find_pass(PassId::Final), nullptr);
    EXPECT_EQ(no_directional.find_pass(PassId::Final)->draws[0].light, kNoLight);
    // A debug view: Unity's layout.
    world.debug_view = DebugView::LightOverdraw;
    EXPECT_EQ(world.plan(RenderingPath::Deferred).deferred_passes, DeferredPasses::Unity);
}

// Passes that cannot change a pixel are left out: reflections at intensity 0; with nothing in the
// G-buffer, the reflections, lights and final decode (they touch only drawn pixels).
TEST(FramePlanner, DeferredLeavesOutPassesThatChangeNothing) {
    SmallWorld world;
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    world.add_light(scene::LightType::Point, glm::vec3(1, 0, -2), 3.0f);
    EXPECT_EQ(pass_ids(world.plan(RenderingPath::Deferred)), (std::vector<PassId>{PassId::Skybox}));
    EXPECT_EQ(pass_ids(world.plan(RenderingPath::Deferred, true)), (std::vector<PassId>{PassId::Skybox, PassId::Post}));
    world.add_object(glm::vec3(1, 0, 0));
    world.reflection_intensity = 0.0f;
    EXPECT_EQ(pass_ids(world.plan(RenderingPath::Deferred)),
              (std::vector<PassId>{PassId::GBuffer, PassId::Lights, PassId::LightStencil, PassId::Lights, PassId::Final,
                                   PassId::Skybox}));
}

// Tiled lighting: every unshadowed visible light, directional ones too, is one instance of the
// one LightTiles dispatch (naming its light as a volume's instance does); a shadowed light keeps
// its volume batch; lights outside the view are in neither.
TEST(FramePlanner, TiledLightingBinsTheUnshadowedLightsInOneDispatch) {
    SmallWorld world;
    world.add_object(glm::vec3(1, 0, 0));
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    world.add_light(scene::LightType::Point, glm::vec3(1, 0, -2), 3.0f);
    world.add_light(scene::LightType::Point, glm::vec3(-1, 0, -2), 3.0f);
    world.add_light(scene::LightType::Point, glm::vec3(0, 0, 100), 3.0f); // behind the camera
    world.add_light(scene::LightType::Spot, glm::vec3(0, 3, 0), 8.0f, scene::ShadowMode::Hard);
    world.lighting = LightingMode::Tiled;
    const FramePlan plan = world.plan(RenderingPath::Deferred);
    EXPECT_EQ(pass_ids(plan),
              (std::vector<PassId>{PassId::Shadows, PassId::GBuffer, PassId::Reflections, PassId::LightTiles,
                                   PassId::LightStencil, PassId::Lights, PassId::Final, PassId::Skybox}));
    const PassPlan* tiles = plan.find_pass(PassId::LightTiles);
    ASSERT_NE(tiles, nullptr);
    ASSERT_EQ(tiles->draws.size(), 1u);
    const DrawCommand& dispatch = tiles->draws[0];
    EXPECT_EQ(dispatch.mesh, kFullscreenTriangle);
    ASSERT_EQ(dispatch.instance_count, 3u);
    EXPECT_EQ(plan.stats.tiled_lights, 3u);
    std::vector<float> types;
    for (std::uint32_t i = 0; i < dispatch.instance_count; ++i) {
        const std::uint32_t light = plan.objects[plan.instances[dispatch.first_instance + i]].material;
        ASSERT_LT(light, plan.lights.size());
        EXPECT_EQ(plan.lights[light].shadow, kNoShadow);
        types.push_back(plan.lights[light].color_type.w);
    }
    std::sort(types.begin(), types.end());
    EXPECT_EQ(types, (std::vector<float>{0.0f, 1.0f, 1.0f})); // the directional and the two points
    const PassPlan* lights = plan.find_pass(PassId::Lights);
    ASSERT_NE(lights, nullptr);
    ASSERT_EQ(lights->draws.size(), 1u);
    EXPECT_TRUE(lights->draws[0].shadowed);
    EXPECT_EQ(lights->draws[0].mesh, kLightPyramid);
    // Volumes: the same lights as volume batches, no dispatch.
    world.lighting = LightingMode::Volumes;
    EXPECT_EQ(world.plan(RenderingPath::Deferred).find_pass(PassId::LightTiles), nullptr);
}

TEST(FramePlanner, MaterialsWithoutADeferredPassAndTransparentOnesAreDrawnForward) {
    SmallWorld world;
    scene::Material forward_only;
    forward_only.supports_deferred = false;
    scene::Material fade;
    fade.mode = scene::RenderingMode::Fade;
    scene::Material cutout;
    cutout.mode = scene::RenderingMode::Cutout;
    world.add_object(glm::vec3(-2, 0, 0), world.materials.add(forward_only));
    world.add_object(glm::vec3(0, 0, 0), world.materials.add(fade));
    world.add_object(glm::vec3(2, 0, 0), world.materials.add(cutout));
    world.add_object(glm::vec3(3, 0, 0));
    const FramePlan plan = world.plan(RenderingPath::Deferred, false, {.dynamic_batching = false, .instancing = false});
    EXPECT_EQ(plan.stats.gbuffer_objects, 2u); // the cutout and the standard cube
    EXPECT_EQ(plan.stats.forward_opaque_objects, 1u);
    EXPECT_EQ(plan.stats.transparent_objects, 1u);
    EXPECT_EQ(draws_in(plan, PassId::GBuffer), 2u);
    EXPECT_EQ(draws_in(plan, PassId::ForwardOpaque), 1u);
    EXPECT_EQ(draws_in(plan, PassId::Transparent), 1u);
    // The forward opaque phase comes after the deferred lighting and the sky, transparency last.
    const std::vector<PassId> ids = pass_ids(plan);
    const auto at = [&](PassId id) { return std::find(ids.begin(), ids.end(), id) - ids.begin(); };
    EXPECT_LT(at(PassId::Final), at(PassId::ForwardOpaque));
    EXPECT_LT(at(PassId::ForwardOpaque), at(PassId::Transparent));
}

TEST(FramePlanner, TransparentObjectsAreDrawnBackToFront) {
    SmallWorld world;
    scene::Material fade;
    fade.mode = scene::RenderingMode::Fade;
    const scene::MaterialHandle a = world.materials.add(fade);
    const scene::MaterialHandle b = world.materials.add(fade);
    // Camera at z = 10 looking down -Z: z = -5 is farthest.
    world.add_object(glm::vec3(0, 0, 2), a);
    world.add_object(glm::vec3(0, 0, -5), b);
    world.add_object(glm::vec3(0, 0, -1), a);
    // Batching off to see every object's draw (adjacent ones could merge, keeping their order).
    const FramePlan plan = world.plan(RenderingPath::Forward, false, {.dynamic_batching = false, .instancing = false});
    const PassPlan* pass = plan.find_pass(PassId::Transparent);
    ASSERT_NE(pass, nullptr);
    ASSERT_EQ(pass->draws.size(), 3u);
    float previous = 1e9f;
    for (const DrawCommand& draw : pass->draws) {
        const float z = model_matrix(plan.objects[plan.instances[draw.first_instance]])[3].z;
        const float distance = 10.0f - z;
        EXPECT_LT(distance, previous);
        previous = distance;
    }
}

TEST(FramePlanner, CulledObjectsAndLightsAreNotDrawn) {
    SmallWorld world;
    world.add_object(glm::vec3(0, 0, 0));
    world.add_object(glm::vec3(0, 0, 50));                               // behind the camera
    world.add_light(scene::LightType::Point, glm::vec3(0, 0, 40), 2.0f); // behind the camera too
    const FramePlan plan = world.plan(RenderingPath::Deferred);
    EXPECT_EQ(plan.stats.renderables, 2u);
    EXPECT_EQ(plan.stats.visible_objects, 1u);
    EXPECT_EQ(plan.stats.visible_lights, 0u);
    EXPECT_EQ(draws_in(plan, PassId::Lights), 0u);
}

TEST(FramePlanner, AdditiveDrawsReferToThePlansLights) {
    SmallWorld world;
    world.add_object(glm::vec3(0, 0, 0));
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    world.add_light(scene::LightType::Point, glm::vec3(0, 1, 0), 5.0f);
    world.add_light(scene::LightType::Spot, glm::vec3(0, 2, 0), 5.0f);
    const FramePlan plan = world.plan(RenderingPath::Forward, false, {.dynamic_batching = false, .instancing = false});
    const PassPlan* add = plan.find_pass(PassId::ForwardAdd);
    ASSERT_NE(add, nullptr);
    ASSERT_EQ(add->draws.size(), 2u);
    for (const DrawCommand& draw : add->draws) {
        ASSERT_LT(draw.light, plan.lights.size());
        EXPECT_NE(plan.lights[draw.light].color_type.w, 0.0f); // not the (main) directional light
    }
    // The queue statistics count the object once, not once per additive draw.
    EXPECT_EQ(plan.stats.forward_objects, 1u);
}

TEST(FramePlanner, ProbesAreDrawnLargerFirstAndObjectsGetTheirs) {
    SmallWorld world;
    world.add_object(glm::vec3(0, 0, 0));
    auto add_probe = [&](glm::vec3 position, glm::vec3 size, int importance) {
        const ecs::Entity e = world.registry.create();
        world.registry.emplace<scene::Transform>(e, scene::Transform{position});
        scene::ReflectionProbe probe;
        probe.box_size = size;
        probe.importance = importance;
        world.registry.emplace<scene::ReflectionProbe>(e, probe);
    };
    add_probe(glm::vec3(0), glm::vec3(4), 1);
    add_probe(glm::vec3(0), glm::vec3(10), 1);
    const FramePlan deferred = world.plan(RenderingPath::Deferred);
    const PassPlan* reflections = deferred.find_pass(PassId::Reflections);
    ASSERT_NE(reflections, nullptr);
    ASSERT_EQ(reflections->draws.size(), 3u); // the sky, then two probe boxes
    EXPECT_EQ(reflections->draws[0].mesh, kFullscreenTriangle);
    ASSERT_EQ(deferred.probes.size(), 2u);
    const auto size_x = [&](const ProbeGpu& p) { return p.box_max_projection.x - p.box_min_blend.x; };
    EXPECT_GT(size_x(deferred.probes[0]), size_x(deferred.probes[1]));

    const FramePlan forward =
        world.plan(RenderingPath::Forward, false, {.dynamic_batching = false, .instancing = false});
    const ObjectGpu& object =
        forward.objects[forward.instances[forward.find_pass(PassId::ForwardBase)->draws[0].first_instance]];
    EXPECT_NE(object.probe[0], kNoObjectProbe);
}

TEST(FramePlanner, ACameraWithoutComponentsIsAClearError) {
    SmallWorld world;
    world.registry.remove<scene::Camera>(world.camera);
    EXPECT_THROW(world.plan(RenderingPath::Forward), Error);
}

TEST(FramePlanner, AMaterialNotInTheTableIsAClearError) {
    SmallWorld world;
    world.add_object(glm::vec3(0), scene::MaterialHandle{7});
    try {
        world.plan(RenderingPath::Forward);
        FAIL();
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("material 7"), std::string::npos) << error.what();
    }
}

TEST(FramePlanner, AMeshNotInTheLibraryIsAClearError) {
    SmallWorld world;
    const ecs::Entity object = world.add_object(glm::vec3(0));
    world.registry.get<scene::MeshRef>(object).mesh = scene::MeshHandle{70000}; // past the key's 16 bits too
    try {
        world.plan(RenderingPath::Deferred);
        FAIL();
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("mesh 70000"), std::string::npos) << error.what();
    }
}

TEST(FramePlanner, EveryDrawStaysWithinThePlansArrays) {
    SmallWorld world;
    for (int i = 0; i < 20; ++i) world.add_object(glm::vec3(float(i % 5) - 2.0f, float(i / 5) - 2.0f, 0));
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    for (int i = 0; i < 6; ++i) world.add_light(scene::LightType::Point, glm::vec3(float(i) - 3.0f, 0, 1), 3.0f);
    for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
        for (const bool instancing : {false, true}) {
            const FramePlan plan = world.plan(path, false, {.dynamic_batching = true, .instancing = instancing});
            for (const PassPlan& pass : plan.passes) {
                for (const DrawCommand& draw : pass.draws) {
                    const bool reads_objects = draw.mesh != kFullscreenTriangle || pass.id == PassId::Lights;
                    if (reads_objects) {
                        ASSERT_LE(draw.first_instance + draw.instance_count, plan.instances.size());
                        for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
                            EXPECT_LT(plan.instances[draw.first_instance + i], plan.objects.size());
                        }
                    }
                    if (draw.light != kNoLight) {
                        EXPECT_LT(draw.light, plan.lights.size());
                    }
                    if (draw.mesh == kDynamicBatch) {
                        EXPECT_LE(draw.first_index + draw.index_count, plan.batched_indices.size());
                    }
                }
            }
        }
    }
}

// Batching reads opaque items' mesh and material from the sort keys: every draw's ids must still be
// its instances' own, with several meshes, materials and a mirrored object in the mix.
TEST(FramePlanner, DrawsCarryTheMeshAndMaterialOfTheirInstances) {
    SmallWorld world;
    const scene::MeshHandle meshes[] = {world.cube, scene::MeshHandle{world.meshes.add(geometry::make_plane(1.0f, 2))},
                                        scene::MeshHandle{world.meshes.add(geometry::make_uv_sphere(0.5f, 8, 8))}};
    const scene::MaterialHandle materials[] = {world.standard, world.materials.add(scene::Material{}),
                                               world.materials.add(scene::Material{})};
    std::vector<std::uint32_t> mesh_of; // per object number i, which its position gives back
    for (int i = 0; i < 30; ++i) {
        const ecs::Entity e =
            world.add_object(glm::vec3(float(i % 6) - 3.0f, float(i / 6) - 2.0f, 0), materials[i % 3]);
        const scene::MeshHandle mesh = meshes[(i / 3) % 3];
        world.registry.get<scene::MeshRef>(e).mesh = mesh;
        mesh_of.push_back(mesh.id);
        if (i == 7) world.registry.get<scene::Transform>(e).scale = glm::vec3(-1.0f, 1.0f, 1.0f);
    }
    world.add_light(scene::LightType::Directional, glm::vec3(0));
    for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
        for (const bool instancing : {false, true}) {
            const FramePlan plan = world.plan(path, false, {.dynamic_batching = false, .instancing = instancing});
            std::size_t checked = 0;
            for (const PassPlan& pass : plan.passes) {
                for (const DrawCommand& draw : pass.draws) {
                    if (draw.mesh >= world.meshes.size()) continue; // full-screen, volumes
                    for (std::uint32_t i = 0; i < draw.instance_count; ++i) {
                        const ObjectGpu& object = plan.objects[plan.instances[draw.first_instance + i]];
                        const glm::vec3 position(model_matrix(object)[3]);
                        const auto number = static_cast<std::size_t>(std::lround((position.y + 2.0f) * 6.0f) +
                                                                     std::lround(position.x + 3.0f));
                        ASSERT_LT(number, mesh_of.size());
                        EXPECT_EQ(draw.mesh, mesh_of[number]);
                        EXPECT_EQ(draw.material, materials[number % 3].id);
                        EXPECT_EQ(draw.material, object.material);
                        EXPECT_EQ(draw.mirrored, number == 7);
                        ++checked;
                    }
                }
            }
            EXPECT_GE(checked, 30u);
        }
    }
}

} // namespace
} // namespace engine::render
