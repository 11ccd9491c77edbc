// Shadows on lavapipe with validation on, tested as geometry: a box floats over a ground plane
// and every ground pixel the camera sees is classified by a ray toward the light (does it hit the
// box?). Pixels whose whole 5x5 neighbourhood agrees (2 px from any shadow edge) must be dark or
// lit as the rays say, for a directional, a spot and a point light, in both paths, at 400x400, and
// in both of the tiers' ways of shadowing a directional light: tier 3's screen-space pass (in HDR,
// as tier 3 draws) and tier 2's cascades sampled by the lighting passes themselves (in LDR).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/assets/image_io.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/backend.hpp"
#include "golden_image.hpp"
#include "headless_runs.hpp"

namespace {

using engine::assets::RgbaImage;
using engine::render::FramePlan;
using engine::render::PassId;
using engine::render::RenderingPath;
using engine::scene::LightType;

constexpr std::uint32_t kSize = 400;

struct Box {
    glm::vec3 min, max;
};

// Where a ray first meets a box (slab test), if it does at t > 0.
std::optional<float> hit(const Box& box, glm::vec3 origin, glm::vec3 direction) {
    float near = 0.0f, far = 1e30f;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(direction[axis]) < 1e-9f) {
            if (origin[axis] < box.min[axis] || origin[axis] > box.max[axis]) return std::nullopt;
            continue;
        }
        float t0 = (box.min[axis] - origin[axis]) / direction[axis];
        float t1 = (box.max[axis] - origin[axis]) / direction[axis];
        if (t0 > t1) std::swap(t0, t1);
        near = std::max(near, t0);
        far = std::min(far, t1);
        if (near > far) return std::nullopt;
    }
    return near > 1e-4f ? std::optional<float>(near) : std::nullopt;
}

// A 20 x 20 ground (top at y = 0) and a 1.2 unit box floating at `caster`, seen from above.
struct ShadowWorld {
    engine::ecs::Registry registry;
    engine::geometry::MeshLibrary meshes;
    engine::scene::MaterialTable materials;
    engine::geometry::MeshHandle cube = meshes.add(engine::geometry::make_cube(1.0f));
    engine::scene::MaterialHandle matte = materials.add([] {
        engine::scene::Material m;
        m.albedo = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
        m.smoothness = 0.0f;
        return m;
    }());
    engine::ecs::Entity camera;
    engine::ecs::Entity ground_entity, caster_entity;
    Box caster;
    LightType light_type = LightType::Directional;
    glm::vec3 light_position{0.0f}, light_direction{0.0f, -1.0f, 0.0f};
    bool instancing = true; // off: Unity's dynamic batching merges the ground and the box
    // Tier 3's screen-space shadows (in HDR), or tier 2's cascades sampled in the lighting (in LDR).
    bool screen_space = true;
    // The tiers' "prefer 32-bit shadow maps": off (16-bit maps, the tiers' default) in most tests.
    bool prefer_32bit_maps = false;
    std::optional<bool> hdr; // nullopt: HDR with the screen-space pass (tier 3), LDR without (tier 2)

    ShadowWorld(glm::vec3 caster_centre, glm::vec3 eye, glm::vec3 look_at) {
        camera = registry.create();
        registry.emplace<engine::scene::Transform>(
            camera,
            engine::scene::Transform{eye, glm::quatLookAtRH(glm::normalize(look_at - eye), glm::vec3(0, 0, -1))});
        engine::scene::Camera c;
        c.near_plane = 0.3f;
        c.far_plane = 60.0f;
        c.fov_y_degrees = 60.0f;
        registry.emplace<engine::scene::Camera>(camera, c);
        ground_entity = add_box(glm::vec3(0.0f, -0.1f, 0.0f), glm::vec3(20.0f, 0.2f, 20.0f));
        caster_entity = add_box(caster_centre, glm::vec3(1.2f));
        caster = {caster_centre - glm::vec3(0.6f), caster_centre + glm::vec3(0.6f)};
    }
    engine::ecs::Entity add_box(glm::vec3 position, glm::vec3 scale) {
        const engine::ecs::Entity e = registry.create();
        registry.emplace<engine::scene::Transform>(
            e, engine::scene::Transform{position, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), scale});
        const engine::geometry::MeshData& mesh = meshes.get(cube);
        registry.emplace<engine::scene::MeshRef>(e, engine::scene::MeshRef{cube, {mesh.bounds_min, mesh.bounds_max}});
        registry.emplace<engine::scene::MaterialRef>(e, engine::scene::MaterialRef{matte});
        return e;
    }
    void add_light(LightType type, glm::vec3 position, glm::vec3 direction, engine::scene::ShadowMode mode) {
        light_type = type;
        light_position = position;
        light_direction = glm::normalize(direction);
        const engine::ecs::Entity e = registry.create();
        const glm::vec3 up = std::abs(light_direction.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        registry.emplace<engine::scene::Transform>(
            e, engine::scene::Transform{position, glm::quatLookAtRH(light_direction, up)});
        engine::scene::Light light;
        light.type = type;
        light.range = 12.0f;
        light.spot_angle_degrees = 100.0f;
        light.intensity = type == LightType::Directional ? 1.0f : 6.0f;
        light.shadows = mode;
        registry.emplace<engine::scene::Light>(e, light);
    }
    FramePlan plan(RenderingPath path,
                   engine::render::ShadowSwitch shadow_switch = engine::render::ShadowSwitch::Scene) {
        engine::scene::update_world_transforms(registry);
        engine::render::PlanRequest request;
        request.camera = camera;
        request.aspect = 1.0f;
        request.view.path = path;
        request.view.hdr = hdr.value_or(screen_space);
        request.view.pixel_light_count = 4;
        request.batching.instancing = instancing;
        engine::render::ShadowSettings& shadows = request.view.shadows;
        shadows.lights = shadow_switch;
        shadows.screen_space = screen_space;
        shadows.prefer_32bit_maps = prefer_32bit_maps;
        shadows.distance = 20.0f;
        shadows.cascades = 2;
        shadows.directional_resolution = 2048;
        shadows.spot_resolution = 1024;
        shadows.point_resolution = 1024;
        request.environment.ambient = glm::vec3(0.02f);
        request.environment.reflection_intensity = 0.0f;
        return engine::render::plan_frame(registry, materials, meshes, request);
    }
    // The world point of the ground seen at pixel (x, y), if the ray meets the ground before 10 units out.
    std::optional<glm::vec3> ground_at(const FramePlan& plan, std::uint32_t x, std::uint32_t y) const {
        const glm::vec2 ndc((float(x) + 0.5f) / kSize * 2.0f - 1.0f, (float(y) + 0.5f) / kSize * 2.0f - 1.0f);
        const glm::mat4& inverse = plan.camera().constants.inverse_view_projection;
        const glm::vec4 a = inverse * glm::vec4(ndc, 0.0f, 1.0f);
        const glm::vec4 b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
        const glm::vec3 origin = glm::vec3(a) / a.w;
        const glm::vec3 direction = glm::normalize(glm::vec3(b) / b.w - origin);
        if (direction.y >= -1e-4f) return std::nullopt;
        if (hit(caster, origin, direction)) return std::nullopt; // the box itself
        const glm::vec3 ground = origin + direction * (-origin.y / direction.y);
        if (std::abs(ground.x) > 9.0f || std::abs(ground.z) > 9.0f) return std::nullopt;
        return ground;
    }
    // 0 lit, 1 shadowed, 2 not ground (or out of the light's reach).
    int classify(const FramePlan& plan, std::uint32_t x, std::uint32_t y) const {
        const std::optional<glm::vec3> ground = ground_at(plan, x, y);
        if (!ground) return 2;
        glm::vec3 to_light = -light_direction;
        if (light_type != LightType::Directional) {
            to_light = light_position - *ground;
            const float distance = glm::length(to_light);
            if (distance > 10.0f) return 2;
            to_light /= distance;
            if (light_type == LightType::Spot && glm::dot(-to_light, light_direction) < std::cos(glm::radians(40.0f))) {
                return 2; // near the cone's edge or outside it
            }
        }
        return hit(caster, *ground + to_light * 1e-3f, to_light) ? 1 : 0;
    }
};

int brightness(const RgbaImage& image, std::uint32_t x, std::uint32_t y) {
    const std::size_t i = (std::size_t(y) * image.width + x) * 4;
    return std::max({image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]});
}

struct Verdict {
    std::size_t shadowed = 0, lit = 0, wrong = 0;
};

// Pixels 2 px or more from any class change must look like their class, judged against the same
// frame without shadows: shadowed ones at most half as bright (only the faint ambient is left), lit
// ones as bright within 3 levels (no acne, no light lost under the box's edges).
Verdict check_shadow_geometry(const ShadowWorld& world, const FramePlan& plan, const RgbaImage& image,
                              const RgbaImage& unshadowed, const std::string& name) {
    std::vector<int> cls(std::size_t(kSize) * kSize);
    for (std::uint32_t y = 0; y < kSize; ++y) {
        for (std::uint32_t x = 0; x < kSize; ++x) cls[y * kSize + x] = world.classify(plan, x, y);
    }
    Verdict verdict;
    RgbaImage marks = image;
    for (std::uint32_t y = 2; y + 2 < kSize; ++y) {
        for (std::uint32_t x = 2; x + 2 < kSize; ++x) {
            const int c = cls[y * kSize + x];
            if (c == 2) continue;
            bool uniform = true;
            for (int dy = -2; dy <= 2 && uniform; ++dy) {
                for (int dx = -2; dx <= 2 && uniform; ++dx) uniform = cls[(y + dy) * kSize + (x + dx)] == c;
            }
            const int without = brightness(unshadowed, x, y);
            if (!uniform || without < 80) continue; // too dim to tell light from shadow
            const int b = brightness(image, x, y);
            const bool right = c == 1 ? b * 2 < without : b + 3 >= without;
            (c == 1 ? verdict.shadowed : verdict.lit) += 1;
            if (!right) {
                ++verdict.wrong;
                const std::size_t i = (std::size_t(y) * kSize + x) * 4;
                marks.pixels[i] = 255;
                marks.pixels[i + 1] = 0;
                marks.pixels[i + 2] = 255;
            }
        }
    }
    engine::assets::write_png(engine::testing::output_path(name + ".png"), image);
    if (verdict.wrong > 0) engine::assets::write_png(engine::testing::output_path(name + "_wrong.png"), marks);
    std::printf("%s: %zu shadowed, %zu lit pixels checked, %zu wrong\n", name.c_str(), verdict.shadowed, verdict.lit,
                verdict.wrong);
    return verdict;
}

RgbaImage render(engine::vulkan::Backend& backend, const FramePlan& plan) {
    backend.render(plan, {.capture = true});
    return backend.captured();
}

struct LightCase {
    const char* name;
    LightType type;
    glm::vec3 position, direction;
};

const LightCase kLights[] = {
    {"directional", LightType::Directional, glm::vec3(0.0f), glm::vec3(0.5f, -1.0f, 0.3f)},
    {"spot", LightType::Spot, glm::vec3(-1.0f, 5.0f, 0.5f), glm::vec3(0.2f, -1.0f, -0.1f)},
    {"point", LightType::Point, glm::vec3(-0.8f, 4.0f, 0.4f), glm::vec3(0.0f, -1.0f, 0.0f)},
};

// The two ways of shadowing a directional light, as tests name them.
std::string mode_name(bool screen_space) { return screen_space ? "screen_space" : "in_pass"; }

// A plan shadows as its world asks: tier 3's screen-space pass or tier 2's cascades in the lighting.
void expect_shadow_mode(const FramePlan& plan, bool screen_space) {
    EXPECT_EQ(plan.screen_space_shadows, screen_space);
    const bool directional = plan.constants.main_light_shadow.z > 0.0f;
    EXPECT_EQ(plan.find_pass(PassId::ScreenShadows) != nullptr, screen_space && directional);
}

class ShadowGeometry : public ::testing::TestWithParam<std::tuple<int, RenderingPath, bool>> {};

TEST_P(ShadowGeometry, ACastersShadowLandsWhereRaysPastItsEdgesMeetTheGround) {
    const LightCase& light = kLights[std::get<0>(GetParam())];
    const RenderingPath path = std::get<1>(GetParam());
    ShadowWorld world(glm::vec3(0.0f, 1.5f, 0.0f), glm::vec3(0.0f, 9.0f, 0.01f), glm::vec3(0.0f));
    world.screen_space = std::get<2>(GetParam());
    world.add_light(light.type, light.position, light.direction, engine::scene::ShadowMode::Hard);
    const FramePlan plan = world.plan(path);
    ASSERT_EQ(plan.stats.shadowed_lights, 1u);
    expect_shadow_mode(plan, world.screen_space);
    engine::vulkan::Backend backend(engine::testing::headless_backend(kSize, kSize));
    backend.upload_meshes(world.meshes);
    const RgbaImage image = render(backend, plan);
    const RgbaImage unshadowed = render(backend, world.plan(path, engine::render::ShadowSwitch::Off));
    const Verdict verdict =
        check_shadow_geometry(world, plan, image, unshadowed,
                              std::string("shadow_geometry_") + light.name + "_" + std::string(path_name(path)) + "_" +
                                  mode_name(world.screen_space));
    EXPECT_GT(verdict.shadowed, 1000u) << "the shadow should cover a good patch of ground";
    EXPECT_GT(verdict.lit, 10000u);
    EXPECT_EQ(verdict.wrong, 0u);
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Lights, ShadowGeometry,
                         ::testing::Combine(::testing::Values(0, 1, 2),
                                            ::testing::Values(RenderingPath::Forward, RenderingPath::Deferred),
                                            ::testing::Bool()),
                         [](const auto& info) {
                             return std::string(kLights[std::get<0>(info.param)].name) + "_" +
                                    std::string(path_name(std::get<1>(info.param))) + "_" +
                                    mode_name(std::get<2>(info.param));
                         });

// The same shadows from 32-bit maps (D32 where the device has it): the tests above use the tiers'
// 16-bit default.
class ShadowGeometry32Bit : public ::testing::TestWithParam<int> {};

TEST_P(ShadowGeometry32Bit, LandsWhereRaysPastTheCastersEdgesMeetTheGround) {
    const LightCase& light = kLights[GetParam()];
    ShadowWorld world(glm::vec3(0.0f, 1.5f, 0.0f), glm::vec3(0.0f, 9.0f, 0.01f), glm::vec3(0.0f));
    world.screen_space = false;
    world.prefer_32bit_maps = true;
    world.add_light(light.type, light.position, light.direction, engine::scene::ShadowMode::Hard);
    const FramePlan plan = world.plan(RenderingPath::Deferred);
    EXPECT_TRUE(plan.shadow_maps_32bit);
    engine::vulkan::Backend backend(engine::testing::headless_backend(kSize, kSize));
    backend.upload_meshes(world.meshes);
    const RgbaImage image = render(backend, plan);
    const RgbaImage unshadowed =
        render(backend, world.plan(RenderingPath::Deferred, engine::render::ShadowSwitch::Off));
    const Verdict verdict =
        check_shadow_geometry(world, plan, image, unshadowed, std::string("shadow_geometry_32bit_") + light.name);
    EXPECT_GT(verdict.shadowed, 1000u);
    EXPECT_EQ(verdict.wrong, 0u);
    backend.wait_idle();
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Lights, ShadowGeometry32Bit, ::testing::Values(0, 1, 2),
                         [](const auto& info) { return std::string(kLights[info.param].name); });

// Two shadowed directional lights from two sides, each box casting both ways. With the
// screen-space pass the lights share the cascades' layers (drawn, collected, drawn again); without
// it each has its own layers, sampled in the lighting. Both give the same image: had the second
// light's collection read the first light's cascades, its shadows would fall the first's way.
TEST(ShadowLayers, TwoDirectionalLightsSharingTheCascadesShadowAsWithLayersOfTheirOwn) {
    const auto make_world = [](bool screen_space) {
        auto world =
            std::make_unique<ShadowWorld>(glm::vec3(-1.5f, 1.5f, 0.0f), glm::vec3(0.0f, 9.0f, 0.01f), glm::vec3(0.0f));
        world->add_box(glm::vec3(1.8f, 1.0f, -1.0f), glm::vec3(0.8f));
        world->screen_space = screen_space;
        world->hdr = false;
        world->add_light(LightType::Directional, glm::vec3(0.0f), glm::vec3(0.6f, -1.0f, 0.2f),
                         engine::scene::ShadowMode::Hard);
        world->add_light(LightType::Directional, glm::vec3(0.0f), glm::vec3(-0.5f, -1.0f, -0.4f),
                         engine::scene::ShadowMode::Hard);
        return world;
    };
    std::vector<RgbaImage> images;
    for (const bool screen_space : {true, false}) {
        const auto world = make_world(screen_space);
        const FramePlan plan = world->plan(RenderingPath::Deferred);
        ASSERT_EQ(plan.stats.shadowed_lights, 2u);
        expect_shadow_mode(plan, screen_space);
        const auto cascades = plan.shadow_map_layers[static_cast<std::size_t>(engine::render::ShadowMapKind::Cascades)];
        EXPECT_EQ(cascades, screen_space ? 2u : 4u) << "two cascades a light, shared with the screen-space pass";
        engine::vulkan::Backend backend(engine::testing::headless_backend(kSize, kSize));
        backend.upload_meshes(world->meshes);
        images.push_back(render(backend, plan));
        if (!screen_space) {
            // Both lights' shadows are in the picture: each darkens ground the other leaves lit.
            const RgbaImage unshadowed =
                render(backend, world->plan(RenderingPath::Deferred, engine::render::ShadowSwitch::Off));
            const auto differs = engine::testing::compare_images(
                images.back(), unshadowed, {.max_channel_difference = 8, .max_fraction_off = 0.01}, nullptr);
            EXPECT_FALSE(differs.passed) << "the shadows cover over 1% of the picture: " << differs.message;
        }
        backend.wait_idle();
        EXPECT_EQ(backend.validation_errors(), 0u);
    }
    RgbaImage difference;
    const auto same = engine::testing::compare_images(
        images[0], images[1], {.max_channel_difference = 6, .max_fraction_off = 0.002}, &difference);
    if (!same.passed) {
        engine::assets::write_png(engine::testing::output_path("shadow_layers_shared.png"), images[0]);
        engine::assets::write_png(engine::testing::output_path("shadow_layers_own.png"), images[1]);
        engine::assets::write_png(engine::testing::output_path("shadow_layers_difference.png"), difference);
    }
    EXPECT_TRUE(same.passed) << same.message;
}

// The camera looks down at ground beside the box, which stands outside its view: its shadow must
// still fall on the visible ground (a depth view culls casters by its own volume, not the camera's).
class ShadowsFromOutsideTheView : public ::testing::TestWithParam<std::tuple<RenderingPath, bool>> {};

TEST_P(ShadowsFromOutsideTheView, ACasterTheCameraCannotSeeStillShadesTheGroundItSees) {
    const RenderingPath path = std::get<0>(GetParam());
    ShadowWorld world(glm::vec3(0.0f, 1.5f, 0.0f), glm::vec3(2.0f, 2.5f, 0.6f), glm::vec3(2.0f, 0.0f, 0.59f));
    world.screen_space = std::get<1>(GetParam());
    world.add_light(LightType::Directional, glm::vec3(0.0f), glm::vec3(0.5f, -1.0f, 0.3f),
                    engine::scene::ShadowMode::Hard);
    const FramePlan plan = world.plan(path);
    expect_shadow_mode(plan, world.screen_space);
    ASSERT_EQ(plan.view_masks.size(), 2u);
    const std::size_t box = plan.objects[0].model_rows[1].w > 1.0f ? 0 : 1; // the one floating at y = 1.5
    EXPECT_EQ(plan.view_masks[box] & 1u, 0u) << "the box is outside the camera's frustum";
    EXPECT_NE(plan.view_masks[box] >> 1, 0u) << "and inside a cascade's";
    engine::vulkan::Backend backend(engine::testing::headless_backend(kSize, kSize));
    backend.upload_meshes(world.meshes);
    const RgbaImage image = render(backend, plan);
    const RgbaImage unshadowed = render(backend, world.plan(path, engine::render::ShadowSwitch::Off));
    const Verdict verdict = check_shadow_geometry(
        world, plan, image, unshadowed,
        "shadow_from_outside_" + std::string(path_name(path)) + "_" + mode_name(world.screen_space));
    EXPECT_GT(verdict.shadowed, 1000u);
    EXPECT_EQ(verdict.wrong, 0u);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Paths, ShadowsFromOutsideTheView,
                         ::testing::Combine(::testing::Values(RenderingPath::Forward, RenderingPath::Deferred),
                                            ::testing::Bool()),
                         [](const auto& info) {
                             return std::string(path_name(std::get<0>(info.param))) + "_" +
                                    mode_name(std::get<1>(info.param));
                         });

// A ground that receives no shadows, or a box that casts none: the ground looks as without shadows.
// With instancing off, as Unity batches: the two boxes would be one dynamic batch, but not when one
// receives shadows and the other does not.
struct SwitchCase {
    const char* name;
    bool ground_receives, box_casts;
};

class ShadowSwitches : public ::testing::TestWithParam<std::tuple<SwitchCase, RenderingPath, bool>> {};

TEST_P(ShadowSwitches, TheGroundLooksAsWithoutShadows) {
    const auto [c, path, screen_space] = GetParam();
    ShadowWorld world(glm::vec3(0.0f, 1.5f, 0.0f), glm::vec3(0.0f, 9.0f, 0.01f), glm::vec3(0.0f));
    world.screen_space = screen_space;
    world.registry.get<engine::scene::MeshRef>(world.ground_entity).receive_shadows = c.ground_receives;
    world.registry.get<engine::scene::MeshRef>(world.caster_entity).cast_shadows = c.box_casts;
    world.instancing = false;
    world.add_light(LightType::Directional, glm::vec3(0.0f), glm::vec3(0.5f, -1.0f, 0.3f),
                    engine::scene::ShadowMode::Hard);
    const FramePlan plan = world.plan(path);
    const PassId scene_pass = path == RenderingPath::Deferred ? PassId::GBuffer : PassId::ForwardBase;
    const std::size_t draws = plan.find_pass(scene_pass)->draws.size();
    EXPECT_EQ(draws, c.ground_receives ? 1u : 2u) << "one dynamic batch unless the receive switches differ";
    engine::vulkan::Backend backend(engine::testing::headless_backend(kSize, kSize));
    backend.upload_meshes(world.meshes);
    const RgbaImage image = render(backend, plan);
    const RgbaImage unshadowed = render(backend, world.plan(path, engine::render::ShadowSwitch::Off));
    std::size_t where_shadow_would_be = 0, differ = 0;
    for (std::uint32_t y = 0; y < kSize; ++y) {
        for (std::uint32_t x = 0; x < kSize; ++x) {
            const int cls = world.classify(plan, x, y);
            if (cls == 2) continue; // the box itself may shadow its own faces
            where_shadow_would_be += cls == 1;
            differ += std::abs(brightness(image, x, y) - brightness(unshadowed, x, y)) > 3;
        }
    }
    engine::assets::write_png(
        engine::testing::output_path(std::string("shadow_switch_") + c.name + "_" + std::string(path_name(path)) + "_" +
                                     mode_name(screen_space) + ".png"),
        image);
    EXPECT_GT(where_shadow_would_be, 1000u);
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Switches, ShadowSwitches,
                         ::testing::Combine(::testing::Values(SwitchCase{"ground_receives_none", false, true},
                                                              SwitchCase{"box_casts_none", true, false}),
                                            ::testing::Values(RenderingPath::Forward, RenderingPath::Deferred),
                                            ::testing::Bool()),
                         [](const auto& info) {
                             return std::string(std::get<0>(info.param).name) + "_" +
                                    std::string(path_name(std::get<1>(info.param))) + "_" +
                                    mode_name(std::get<2>(info.param));
                         });

} // namespace
