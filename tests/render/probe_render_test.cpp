// Reflection probes on lavapipe with validation on, tested as geometry: a mirror floor in a closed
// room whose six walls glow in six colours, one box-projected probe matching the room. Each floor
// pixel must show the wall that its mirrored view ray hits (box projection makes this exact away
// from the walls' edges); without box projection it is measurably wrong. And the prefilter keeps
// a uniformly coloured map's colour at every mip.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/assets/image_io.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/render/debug_view.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/probe_capture.hpp"
#include "engine/render/sky_ambient.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/backend.hpp"
#include "headless_runs.hpp"

namespace {

using engine::render::FramePlan;
using engine::render::RenderingPath;

constexpr std::uint32_t kSize = 200;
// The room's inside: x -3..3, y 0..4, z -3..3; walls 0.2 thick outside it.
constexpr glm::vec3 kRoomMin{-3.0f, 0.0f, -3.0f};
constexpr glm::vec3 kRoomMax{3.0f, 4.0f, 3.0f};
// +X, -X, +Y (ceiling), +Z, -Z walls' emission (the floor is the mirror).
const std::array<glm::vec3, 6> kWallColours = {glm::vec3(0.8f, 0.1f, 0.1f), glm::vec3(0.1f, 0.8f, 0.1f),
                                               glm::vec3(0.1f, 0.1f, 0.8f), glm::vec3(0.0f),
                                               glm::vec3(0.8f, 0.8f, 0.1f), glm::vec3(0.1f, 0.8f, 0.8f)};

struct MirrorRoom {
    engine::ecs::Registry registry;
    engine::geometry::MeshLibrary meshes;
    engine::scene::MaterialTable materials;
    engine::geometry::MeshHandle cube = meshes.add(engine::geometry::make_cube(1.0f));
    engine::ecs::Entity camera;
    glm::vec3 eye{1.2f, 3.0f, 2.2f};

    explicit MirrorRoom(bool box_projection) {
        camera = registry.create();
        const glm::vec3 look_at(-0.5f, 0.0f, -0.8f);
        registry.emplace<engine::scene::Transform>(
            camera,
            engine::scene::Transform{eye, glm::quatLookAtRH(glm::normalize(look_at - eye), glm::vec3(0, 1, 0))});
        engine::scene::Camera c;
        c.near_plane = 0.1f;
        c.far_plane = 50.0f;
        c.fov_y_degrees = 70.0f;
        registry.emplace<engine::scene::Camera>(camera, c);
        const glm::vec3 centre = (kRoomMin + kRoomMax) * 0.5f, size = kRoomMax - kRoomMin;
        const float t = 0.2f;
        add_wall(glm::vec3(kRoomMax.x + t / 2, centre.y, centre.z), glm::vec3(t, size.y + 2 * t, size.z + 2 * t), 0);
        add_wall(glm::vec3(kRoomMin.x - t / 2, centre.y, centre.z), glm::vec3(t, size.y + 2 * t, size.z + 2 * t), 1);
        add_wall(glm::vec3(centre.x, kRoomMax.y + t / 2, centre.z), glm::vec3(size.x + 2 * t, t, size.z + 2 * t), 2);
        add_wall(glm::vec3(centre.x, centre.y, kRoomMax.z + t / 2), glm::vec3(size.x + 2 * t, size.y + 2 * t, t), 4);
        add_wall(glm::vec3(centre.x, centre.y, kRoomMin.z - t / 2), glm::vec3(size.x + 2 * t, size.y + 2 * t, t), 5);
        engine::scene::Material mirror;
        mirror.albedo = glm::vec4(1.0f);
        mirror.metallic = 1.0f;
        mirror.smoothness = 1.0f;
        add_box(glm::vec3(centre.x, -t / 2, centre.z), glm::vec3(size.x + 2 * t, t, size.z + 2 * t), mirror);
        // The probe off the room's centre: without box projection its view of the walls is wrong.
        const engine::ecs::Entity probe = registry.create();
        const glm::vec3 probe_at(-1.5f, 1.0f, 1.2f);
        registry.emplace<engine::scene::Transform>(probe, engine::scene::Transform{probe_at});
        engine::scene::ReflectionProbe p;
        // The box reaches just below the floor's top, so the floor lies in it (upward rays never
        // meet its bottom).
        p.box_size = size + glm::vec3(0.0f, 0.5f, 0.0f);
        p.center_offset = centre - glm::vec3(0.0f, 0.25f, 0.0f) - probe_at;
        p.blend_distance = 0.0f;
        p.box_projection = box_projection;
        p.resolution = 128;
        p.near_plane = 0.05f;
        registry.emplace<engine::scene::ReflectionProbe>(probe, p);
        engine::scene::update_world_transforms(registry);
    }
    void add_wall(glm::vec3 at, glm::vec3 scale, int colour) {
        engine::scene::Material m;
        m.albedo = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        m.emission = kWallColours[colour];
        m.smoothness = 0.0f;
        add_box(at, scale, m);
    }
    void add_box(glm::vec3 at, glm::vec3 scale, const engine::scene::Material& material) {
        const engine::ecs::Entity e = registry.create();
        registry.emplace<engine::scene::Transform>(e, engine::scene::Transform{at, glm::quat(1, 0, 0, 0), scale});
        const engine::geometry::MeshData& mesh = meshes.get(cube);
        registry.emplace<engine::scene::MeshRef>(e, engine::scene::MeshRef{cube, {mesh.bounds_min, mesh.bounds_max}});
        registry.emplace<engine::scene::MaterialRef>(e, engine::scene::MaterialRef{materials.add(material)});
    }
    engine::render::PlanRequest request(RenderingPath path) const {
        engine::render::PlanRequest r;
        r.camera = camera;
        r.aspect = 1.0f;
        r.view.path = path;
        r.view.hdr = true;
        r.environment.ambient = glm::vec3(0.0f);
        return r;
    }
    // Every face of the probe (slot 1), as the demo's probe updater does, then its prefilter.
    void capture(engine::vulkan::Backend& backend, RenderingPath path) {
        engine::render::FramePlanner planner;
        FramePlan face_plan;
        for (std::uint32_t face = 0; face < engine::render::kCubeFaces; ++face) {
            engine::render::PlanRequest r = request(path);
            r.view = engine::render::capture_view_settings(r.view);
            r.capture = engine::render::PlanRequest::Capture{glm::vec3(-1.5f, 1.0f, 1.2f), face, 0.05f, 50.0f};
            planner.plan(registry, materials, meshes, r, face_plan);
            backend.capture_probe_face(face_plan, engine::render::probe_map_slot(0), face, 128);
        }
        backend.prefilter_probe(engine::render::probe_map_slot(0));
    }
};

// Which wall the mirrored ray from the floor point meets, or none when the hit lies within
// `margin` of an edge between two walls (where texel filtering mixes them).
std::optional<int> wall_seen(glm::vec3 floor, glm::vec3 direction, float margin) {
    float best = 1e30f;
    int axis_hit = -1;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(direction[axis]) < 1e-6f) continue;
        const float bound = direction[axis] > 0 ? kRoomMax[axis] : kRoomMin[axis];
        const float t = (bound - floor[axis]) / direction[axis];
        if (t > 0 && t < best) {
            best = t;
            axis_hit = axis;
        }
    }
    const glm::vec3 p = floor + direction * best;
    for (int axis = 0; axis < 3; ++axis) {
        if (axis == axis_hit) continue;
        if (p[axis] - kRoomMin[axis] < margin || kRoomMax[axis] - p[axis] < margin) return std::nullopt;
    }
    const bool positive = direction[axis_hit] > 0;
    switch (axis_hit) {
        case 0:
            return positive ? 0 : 1;
        case 1:
            return positive ? 2 : 3;
        default:
            return positive ? 4 : 5;
    }
}

// The wall colour nearest a pixel (sRGB output of linear emission).
int nearest_wall(const engine::assets::RgbaImage& image, std::uint32_t x, std::uint32_t y) {
    const std::uint8_t* px = &image.pixels[(std::size_t(y) * image.width + x) * 4];
    int best = -1;
    float best_distance = 1e30f;
    for (int w = 0; w < 6; ++w) {
        if (w == 3) continue;
        float d = 0.0f;
        for (int c = 0; c < 3; ++c) {
            const float linear = kWallColours[w][c];
            const float srgb = linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
            d += (srgb * 255.0f - px[c]) * (srgb * 255.0f - px[c]);
        }
        if (d < best_distance) {
            best_distance = d;
            best = w;
        }
    }
    return best;
}

struct Tally {
    int checked = 0, wrong = 0;
};

Tally check_mirror(MirrorRoom& room, RenderingPath path, bool box_projection) {
    engine::vulkan::BackendOptions options;
    options.width = kSize;
    options.height = kSize;
    options.device_preference = engine::testing::device_preference();
    engine::vulkan::Backend backend(options);
    backend.upload_meshes(room.meshes);
    room.capture(backend, path);
    engine::render::PlanRequest request = room.request(path);
    request.view.probe_box_projection = box_projection;
    const FramePlan plan = engine::render::plan_frame(room.registry, room.materials, room.meshes, request);
    backend.render(plan, {.capture = true});
    const engine::assets::RgbaImage& image = backend.captured();
    EXPECT_EQ(backend.validation_errors(), 0u);
    if (const char* dir = std::getenv("ENGINE_TEST_OUTPUT")) {
        engine::assets::write_png(std::string(dir) + "/mirror_room_" +
                                      (path == RenderingPath::Forward ? "forward" : "deferred") +
                                      (box_projection ? "_projected" : "_plain") + ".png",
                                  image);
    }
    Tally tally;
    const glm::mat4& inverse = plan.camera().constants.inverse_view_projection;
    for (std::uint32_t y = 0; y < kSize; ++y) {
        for (std::uint32_t x = 0; x < kSize; ++x) {
            const glm::vec2 ndc((float(x) + 0.5f) / kSize * 2.0f - 1.0f, (float(y) + 0.5f) / kSize * 2.0f - 1.0f);
            const glm::vec4 a = inverse * glm::vec4(ndc, 0.0f, 1.0f);
            const glm::vec4 b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::vec3 origin = glm::vec3(a) / a.w;
            const glm::vec3 direction = glm::normalize(glm::vec3(b) / b.w - origin);
            if (direction.y >= -1e-3f) continue;
            const glm::vec3 floor = origin + direction * (-origin.y / direction.y);
            if (floor.x < kRoomMin.x + 0.2f || floor.x > kRoomMax.x - 0.2f || floor.z < kRoomMin.z + 0.2f ||
                floor.z > kRoomMax.z - 0.2f) {
                continue;
            }
            const std::optional<int> wall = wall_seen(floor, glm::vec3(direction.x, -direction.y, direction.z), 0.25f);
            if (!wall) continue;
            ++tally.checked;
            if (nearest_wall(image, x, y) != *wall) ++tally.wrong;
        }
    }
    return tally;
}

class MirrorRoomTest : public ::testing::TestWithParam<RenderingPath> {};

TEST_P(MirrorRoomTest, EveryFloorPixelShowsTheWallItsMirroredRayHits) {
    MirrorRoom room(true);
    const Tally tally = check_mirror(room, GetParam(), true);
    std::printf("box projection on: %d of %d floor pixels show another wall\n", tally.wrong, tally.checked);
    EXPECT_GT(tally.checked, 5000);
    EXPECT_LE(tally.wrong, tally.checked / 200) << tally.wrong << " of " << tally.checked;
}

TEST_P(MirrorRoomTest, WithoutBoxProjectionTheWallsLandWrong) {
    MirrorRoom room(true);
    const Tally tally = check_mirror(room, GetParam(), false);
    std::printf("box projection off: %d of %d floor pixels show another wall\n", tally.wrong, tally.checked);
    EXPECT_GT(tally.wrong, tally.checked / 10) << tally.wrong << " of " << tally.checked;
}

INSTANTIATE_TEST_SUITE_P(Paths, MirrorRoomTest, ::testing::Values(RenderingPath::Forward, RenderingPath::Deferred),
                         [](const auto& info) {
                             return info.param == RenderingPath::Forward ? "Forward" : "Deferred";
                         });

// The panel's look at a probe: its captured cube as a cross. In the mirror room each face of the
// probe's mip 0 sees one wall, so each cell's centre shows that wall's emission: +X red, -X green,
// +Y (the ceiling) blue, +Z yellow, -Z cyan.
TEST(ShownProbe, TheCrossShowsEachFaceWhereItsWallIs) {
    MirrorRoom room(true);
    engine::vulkan::BackendOptions options;
    options.width = 160;
    options.height = 120; // cells of 40 x 40
    options.device_preference = engine::testing::device_preference();
    engine::vulkan::Backend backend(options);
    backend.upload_meshes(room.meshes);
    room.capture(backend, RenderingPath::Forward);
    for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
        engine::render::PlanRequest request = room.request(path);
        request.view.shown_probe = 0;
        request.view.shown_probe_mip = 0;
        const FramePlan plan = engine::render::plan_frame(room.registry, room.materials, room.meshes, request);
        ASSERT_EQ(plan.shown_map.kind, engine::render::ShownMap::Kind::EnvironmentMap);
        backend.render(plan, {.capture = true});
        const engine::assets::RgbaImage& image = backend.captured();
        // Cell (column, row) of the 4 x 3 grid, and the wall its face sees.
        const std::array<std::pair<glm::ivec2, int>, 5> cells = {
            {{{2, 1}, 0}, {{0, 1}, 1}, {{1, 0}, 2}, {{1, 1}, 4}, {{3, 1}, 5}}};
        for (const auto& [cell, wall] : cells) {
            const std::uint32_t x = cell.x * 40 + 20, y = cell.y * 40 + 20;
            EXPECT_EQ(nearest_wall(image, x, y), wall) << "cell " << cell.x << ", " << cell.y;
        }
        const std::uint8_t* corner = &image.pixels[(std::size_t(100) * image.width + 10) * 4];
        EXPECT_EQ(corner[0] + corner[1] + corner[2], 0) << "outside the cross: black";
    }
    // Without a probe to show (an index past the last), the frame is the image again.
    engine::render::PlanRequest request = room.request(RenderingPath::Forward);
    request.view.shown_probe = 5;
    EXPECT_EQ(engine::render::plan_frame(room.registry, room.materials, room.meshes, request).shown_map.kind,
              engine::render::ShownMap::Kind::None);
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// Unity's ambient source "Skybox": a white diffuse sphere lit by nothing but the sky's ambient
// shows, at every pixel, its albedo's diffuse part times the sky's harmonics at that pixel's
// normal (found by intersecting the pixel's ray with the sphere): blue on top, the ground's brown
// below. Both paths, HDR (so the output is the linear colour, clamped, then sRGB).
TEST(SkyAmbient, ASkyLitSphereShowsTheSkysHarmonicsAtItsNormals) {
    engine::ecs::Registry registry;
    engine::geometry::MeshLibrary meshes;
    engine::scene::MaterialTable materials;
    const engine::ecs::Entity camera = registry.create();
    const glm::vec3 eye(0.0f, 0.0f, 4.0f);
    registry.emplace<engine::scene::Transform>(camera, engine::scene::Transform{eye});
    engine::scene::Camera c;
    c.fov_y_degrees = 40.0f;
    registry.emplace<engine::scene::Camera>(camera, c);
    const engine::geometry::MeshHandle sphere = meshes.add(engine::geometry::make_uv_sphere(1.0f, 64, 128));
    const engine::ecs::Entity ball = registry.create();
    registry.emplace<engine::scene::Transform>(ball, engine::scene::Transform{glm::vec3(0.0f)});
    const engine::geometry::MeshData& mesh = meshes.get(sphere);
    registry.emplace<engine::scene::MeshRef>(ball, engine::scene::MeshRef{sphere, {mesh.bounds_min, mesh.bounds_max}});
    engine::scene::Material white;
    white.albedo = glm::vec4(1.0f);
    white.metallic = 0.0f;
    white.smoothness = 0.0f;
    registry.emplace<engine::scene::MaterialRef>(ball, engine::scene::MaterialRef{materials.add(white)});
    engine::scene::update_world_transforms(registry);

    engine::render::PlanRequest request;
    request.camera = camera;
    request.aspect = 1.0f;
    request.view.hdr = true;
    request.environment.sky_zenith = glm::vec3(0.1f, 0.3f, 0.9f);
    request.environment.sky_horizon = glm::vec3(0.7f, 0.75f, 0.8f);
    request.environment.ground = glm::vec3(0.4f, 0.25f, 0.1f);
    request.environment.ambient = glm::vec3(1.0f, 0.0f, 1.0f); // not used: the source is the sky
    request.environment.ambient_from_sky = true;
    request.environment.reflection_intensity = 0.0f; // the ambient alone
    const engine::render::AmbientSh sh = engine::render::sky_ambient_sh(
        request.environment.sky_zenith, request.environment.sky_horizon, request.environment.ground, 1.0f);

    engine::vulkan::BackendOptions options;
    options.width = options.height = 96;
    options.device_preference = engine::testing::device_preference();
    engine::vulkan::Backend backend(options);
    backend.upload_meshes(meshes);
    for (const RenderingPath path : {RenderingPath::Forward, RenderingPath::Deferred}) {
        request.view.path = path;
        const FramePlan plan = engine::render::plan_frame(registry, materials, meshes, request);
        backend.render(plan, {.capture = true});
        const engine::assets::RgbaImage& image = backend.captured();
        const glm::mat4& inverse = plan.camera().constants.inverse_view_projection;
        int checked = 0, worst = 0;
        for (std::uint32_t y = 0; y < 96; ++y) {
            for (std::uint32_t x = 0; x < 96; ++x) {
                const glm::vec2 ndc((float(x) + 0.5f) / 96.0f * 2.0f - 1.0f, (float(y) + 0.5f) / 96.0f * 2.0f - 1.0f);
                const glm::vec4 far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
                const glm::vec3 d = glm::normalize(glm::vec3(far) / far.w - eye);
                // |eye + t d| = 1, away from the silhouette (where the mesh's facets differ most).
                const float b = glm::dot(eye, d), disc = b * b - (glm::dot(eye, eye) - 1.0f);
                if (disc < 0.15f) continue;
                const glm::vec3 normal = glm::normalize(eye + d * (-b - std::sqrt(disc)));
                const glm::vec3 linear = glm::clamp(0.96f * engine::render::evaluate_ambient(sh, normal), 0.0f, 1.0f);
                const std::uint8_t* px = &image.pixels[(std::size_t(y) * 96 + x) * 4];
                for (int ch = 0; ch < 3; ++ch) {
                    const float v = linear[ch];
                    const float srgb = v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
                    worst = std::max(worst, std::abs(int(std::lround(srgb * 255.0f)) - int(px[ch])));
                }
                ++checked;
            }
        }
        EXPECT_GT(checked, 2000);
        EXPECT_LE(worst, 3) << (path == RenderingPath::Forward ? "forward" : "deferred") << ": off by " << worst
                            << "/255";
    }
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// A probe that sees one colour everywhere (a world of nothing but a uniform sky) keeps that
// colour at every mip of its prefiltered map: the convolution's weights are normalised.
TEST(Prefilter, AUniformlyColouredProbeKeepsItsMeanAtEveryMip) {
    engine::vulkan::BackendOptions options;
    options.width = 16;
    options.height = 16;
    options.device_preference = engine::testing::device_preference();
    engine::vulkan::Backend backend(options);
    engine::ecs::Registry registry;
    engine::geometry::MeshLibrary meshes;
    engine::scene::MaterialTable materials;
    engine::render::PlanRequest request;
    const glm::vec3 colour(0.6f, 0.3f, 0.15f);
    request.environment.sky_zenith = request.environment.sky_horizon = request.environment.ground = colour;
    request.view = engine::render::capture_view_settings(request.view);
    FramePlan plan;
    engine::render::FramePlanner planner;
    for (std::uint32_t face = 0; face < engine::render::kCubeFaces; ++face) {
        request.capture = engine::render::PlanRequest::Capture{glm::vec3(0.0f), face, 0.1f, 10.0f};
        planner.plan(registry, materials, meshes, request, plan);
        backend.capture_probe_face(plan, 1, face, 64);
    }
    backend.prefilter_probe(1);
    ASSERT_TRUE(backend.environment_map_ready(1));
    const std::uint32_t mips = backend.environment_map_mips(1);
    EXPECT_EQ(mips, engine::render::kProbeMipSteps + 1);
    for (std::uint32_t mip = 0; mip < mips; ++mip) {
        const engine::vulkan::CubeMapImage map = backend.read_environment_map(1, mip);
        for (std::uint32_t f = 0; f < 6; ++f) {
            double mean[3] = {0, 0, 0};
            for (std::uint32_t y = 0; y < map.size; ++y) {
                for (std::uint32_t x = 0; x < map.size; ++x) {
                    const auto t = map.texel(f, x, y);
                    for (int c = 0; c < 3; ++c) mean[c] += t[c];
                }
            }
            for (int c = 0; c < 3; ++c) {
                mean[c] /= double(map.size) * map.size;
                EXPECT_NEAR(mean[c], colour[c], 1.0 / 255.0) << "mip " << mip << " face " << f << " channel " << c;
            }
        }
    }
    EXPECT_EQ(backend.validation_errors(), 0u);
}

// The probe-weights view over a ground seen from above, where each probe's box lands is known:
// a big probe, a small one inside it, and one alone with a blend distance of 2.
struct WeightsGround {
    engine::ecs::Registry registry;
    engine::geometry::MeshLibrary meshes;
    engine::scene::MaterialTable materials;
    engine::ecs::Entity camera;

    // `big_importance`: the big probe's importance (the small one's is 1).
    explicit WeightsGround(int big_importance) {
        camera = registry.create();
        const glm::vec3 eye(-3.0f, 16.0f, 0.0f);
        registry.emplace<engine::scene::Transform>(
            camera, engine::scene::Transform{eye, glm::quatLookAtRH(glm::vec3(0, -1, 0), glm::vec3(0, 0, -1))});
        engine::scene::Camera c;
        c.near_plane = 0.5f;
        c.far_plane = 40.0f;
        c.fov_y_degrees = 70.0f;
        registry.emplace<engine::scene::Camera>(camera, c);
        const engine::geometry::MeshHandle plane = meshes.add(engine::geometry::make_plane(40.0f));
        const engine::ecs::Entity ground = registry.create();
        registry.emplace<engine::scene::Transform>(ground, engine::scene::Transform{glm::vec3(0.0f)});
        const engine::geometry::MeshData& mesh = meshes.get(plane);
        registry.emplace<engine::scene::MeshRef>(ground,
                                                 engine::scene::MeshRef{plane, {mesh.bounds_min, mesh.bounds_max}});
        registry.emplace<engine::scene::MaterialRef>(ground, engine::scene::MaterialRef{materials.add({})});
        add_probe(glm::vec3(0.0f), glm::vec3(12.0f, 4.0f, 12.0f), 0.0f, big_importance); // probe 0: x, z -6..6
        add_probe(glm::vec3(2.0f, 0.0f, 2.0f), glm::vec3(4.0f), 0.0f, 1);                // probe 1: x, z 0..4
        add_probe(glm::vec3(-12.0f, 0.0f, 0.0f), glm::vec3(4.0f), 2.0f, 1);              // probe 2: x -14..-10
        engine::scene::update_world_transforms(registry);
    }
    void add_probe(glm::vec3 centre, glm::vec3 size, float blend, int importance) {
        const engine::ecs::Entity e = registry.create();
        registry.emplace<engine::scene::Transform>(e, engine::scene::Transform{centre + glm::vec3(0.0f, 1.0f, 0.0f)});
        engine::scene::ReflectionProbe p;
        p.box_size = size;
        p.center_offset = glm::vec3(0.0f, -1.0f, 0.0f);
        p.blend_distance = blend;
        p.importance = importance;
        registry.emplace<engine::scene::ReflectionProbe>(e, p);
    }
};

struct WeightsImage {
    engine::assets::RgbaImage image;
    glm::mat4 view_projection;
    std::vector<engine::render::ProbeGpu> probes; // the plan's, whose order the colours follow
    // The view's colour of the probe whose box is centred at `centre` (x, z).
    glm::vec3 colour_of(glm::vec2 centre) const {
        for (std::uint32_t p = 0; p < probes.size(); ++p) {
            const glm::vec3 mid = (glm::vec3(probes[p].box_min_blend) + glm::vec3(probes[p].box_max_projection)) * 0.5f;
            if (glm::distance(glm::vec2(mid.x, mid.z), centre) < 1e-3f) return engine::render::probe_weight_colour(p);
        }
        ADD_FAILURE() << "no probe centred at " << centre.x << ", " << centre.y;
        return glm::vec3(-1.0f);
    }
    // The view's colour at a ground point, 0..1 (the view stores linear values as they are).
    glm::vec3 at(glm::vec3 world) const {
        const glm::vec4 clip = view_projection * glm::vec4(world, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        const auto x = static_cast<std::uint32_t>((ndc.x * 0.5f + 0.5f) * float(image.width));
        const auto y = static_cast<std::uint32_t>((ndc.y * 0.5f + 0.5f) * float(image.height));
        const std::uint8_t* px = &image.pixels[(std::size_t(y) * image.width + x) * 4];
        return glm::vec3(px[0], px[1], px[2]) / 255.0f;
    }
};

WeightsImage render_weights(const WeightsGround& scene) {
    engine::vulkan::BackendOptions options;
    options.width = 200;
    options.height = 120;
    options.device_preference = engine::testing::device_preference();
    engine::vulkan::Backend backend(options);
    backend.upload_meshes(scene.meshes);
    engine::render::PlanRequest request;
    request.camera = scene.camera;
    request.aspect = 200.0f / 120.0f;
    request.view.path = RenderingPath::Deferred;
    request.view.debug_view = engine::render::DebugView::ProbeWeights;
    const FramePlan plan = engine::render::plan_frame(scene.registry, scene.materials, scene.meshes, request);
    EXPECT_EQ(plan.probes.size(), 3u);
    backend.render(plan, {.capture = true});
    EXPECT_EQ(backend.validation_errors(), 0u);
    if (const char* dir = std::getenv("ENGINE_TEST_OUTPUT")) {
        engine::assets::write_png(std::string(dir) + "/probe_weights.png", backend.captured());
    }
    return {backend.captured(), plan.camera().constants.view_projection, plan.probes};
}

void expect_colour(const WeightsImage& shot, glm::vec3 world, glm::vec3 expected, const char* what) {
    const glm::vec3 got = shot.at(world);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 2.0f / 255.0f) << what << ", channel " << c;
}

// Unity's order: larger boxes first, so a smaller probe inside a larger one wins inside its box;
// unless the larger one is more important, which then draws last and covers it.
TEST(ProbeWeights, TheSmallerProbeWinsUnlessTheLargerIsMoreImportant) {
    const glm::vec2 big(0.0f, 0.0f), small(2.0f, 2.0f);
    const WeightsImage equal = render_weights(WeightsGround(1));
    expect_colour(equal, glm::vec3(2.0f, 0.0f, 2.0f), equal.colour_of(small), "inside the small box");
    expect_colour(equal, glm::vec3(-3.0f, 0.0f, -3.0f), equal.colour_of(big), "inside the big box only");
    expect_colour(equal, glm::vec3(-8.0f, 0.0f, 5.0f), glm::vec3(0.0f), "outside every box: the sky's black");
    const WeightsImage important = render_weights(WeightsGround(2));
    expect_colour(important, glm::vec3(2.0f, 0.0f, 2.0f), important.colour_of(big), "the more important big box");
    expect_colour(important, glm::vec3(-3.0f, 0.0f, -3.0f), important.colour_of(big), "inside the big box only");
}

// The blend distance: full weight inside the box, falling linearly to 0 over 2 units outside it
// (over the sky's black, so the colour is the weight).
TEST(ProbeWeights, AProbeFadesLinearlyOverItsBlendDistance) {
    const WeightsImage shot = render_weights(WeightsGround(1));
    const glm::vec3 colour = shot.colour_of(glm::vec2(-12.0f, 0.0f));
    for (const float x : {-12.0f, -10.2f, -9.5f, -9.0f, -8.5f, -7.8f}) {
        const float outside = std::max(0.0f, x - -10.0f);
        const float weight = std::max(0.0f, 1.0f - outside / 2.0f);
        const glm::vec3 got = shot.at(glm::vec3(x, 0.0f, 0.0f));
        // A pixel covers about 0.15 units here: allow the weight's change across one.
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], colour[c] * weight, 0.05f) << "x = " << x << ", channel " << c;
    }
}

} // namespace
