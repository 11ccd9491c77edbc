// The whole CPU frontend (extract, cull, classify, sort, batch, light volumes, probes, passes) at
// 1k, 10k and 100k renderables with 64 point lights, on one core, next to a memcpy of the same
// component bytes (Transform, WorldTransform, MeshRef, MaterialRef: 136 bytes a renderable) in
// the same run. `per_renderable` is the time per renderable; compare the two as a ratio.
//
//   FrontendDeferred/N      the deferred path, instancing on (the default)
//   FrontendDeferredUnity/N the deferred path, instancing off (Unity's dynamic batching only)
//   FrontendForward/N       the forward path: per-object light selection and additive draws
//   FrontendDeferredDepthViews/N  FrontendDeferred with 8 depth-only views planned with the camera:
//                           2 directional lights x 4 shadow cascades (Unity's 4-cascade splits of
//                           a shadow distance of half the camera's far plane), each an
//                           orthographic box around its slice of the camera frustum in the
//                           light's space, extended toward the light to the world's bounds
//   MemcpyComponents/N      the yardstick
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/geometry/primitives.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"

namespace {

using namespace engine;

constexpr int kLights = 64;

// N renderables on a square field in front of the camera (most of them visible), 8 materials,
// cubes and spheres, and 64 point lights of range 4 scattered over the field.
struct BenchWorld {
    ecs::Registry registry;
    scene::MaterialTable materials;
    geometry::MeshLibrary meshes;
    ecs::Entity camera;
    float side = 0.0f; // the field is x in [-side / 2, side / 2], z in [-side, 0]

    explicit BenchWorld(int count) {
        std::mt19937 random(1234);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        side = std::sqrt(static_cast<float>(count)) * 1.5f;
        const scene::MeshHandle cube{meshes.add(geometry::make_cube(1.0f))};
        const scene::MeshHandle sphere{meshes.add(geometry::make_uv_sphere(0.5f, 16, 32))};
        std::vector<scene::MaterialHandle> handles;
        for (int m = 0; m < 8; ++m) {
            scene::Material material;
            material.albedo = glm::vec4(unit(random), unit(random), unit(random), 1.0f);
            handles.push_back(materials.add(material));
        }
        for (int i = 0; i < count; ++i) {
            const ecs::Entity e = registry.create();
            const glm::vec3 position((unit(random) - 0.5f) * side, 0.5f, -unit(random) * side);
            registry.emplace<scene::Transform>(e, scene::Transform{position});
            const scene::MeshHandle mesh = i % 4 == 0 ? sphere : cube;
            const geometry::MeshData& data = meshes.get(mesh);
            registry.emplace<scene::MeshRef>(e, scene::MeshRef{mesh, {data.bounds_min, data.bounds_max}});
            registry.emplace<scene::MaterialRef>(e, scene::MaterialRef{handles[static_cast<std::size_t>(i % 8)]});
        }
        for (int i = 0; i < kLights; ++i) {
            const ecs::Entity e = registry.create();
            registry.emplace<scene::Transform>(
                e, scene::Transform{glm::vec3((unit(random) - 0.5f) * side, 1.5f, -unit(random) * side)});
            scene::Light light;
            light.type = scene::LightType::Point;
            light.range = 4.0f;
            registry.emplace<scene::Light>(e, light);
        }
        camera = registry.create();
        registry.emplace<scene::Transform>(camera,
                                           scene::Transform{glm::vec3(0.0f, side * 0.6f, side * 0.35f),
                                                            glm::angleAxis(glm::radians(-45.0f), glm::vec3(1, 0, 0))});
        scene::Camera c;
        c.fov_y_degrees = 90.0f;
        c.far_plane = side * 4.0f;
        registry.emplace<scene::Camera>(camera, c);
        scene::update_world_transforms(registry);
    }
};

// What 2 directional lights x 4 shadow cascades ask for: per light, 4 orthographic views, each
// the light-space bounding box of one slice of the camera frustum (Unity's 4-cascade splits: 6.7%,
// 13.3%, 26.7% and 53.3% of the shadow distance, here half the camera's far plane), its near plane
// pulled back toward the light to the world's bounds so every caster between the two is in.
std::vector<render::DepthViewRequest> shadow_cascades(const BenchWorld& world, float aspect) {
    const scene::Camera& camera = world.registry.get<scene::Camera>(world.camera);
    const glm::mat4& camera_world = world.registry.get<scene::WorldTransform>(world.camera).matrix;
    const glm::vec3 eye = scene::world_position(camera_world);
    const glm::vec3 forward = scene::world_forward(camera_world);
    const glm::vec3 right = glm::normalize(glm::vec3(camera_world[0]));
    const glm::vec3 up = glm::normalize(glm::vec3(camera_world[1]));
    const float tan_y = std::tan(glm::radians(camera.fov_y_degrees) * 0.5f);
    const float tan_x = tan_y * aspect;
    const float shadow_distance = camera.far_plane * 0.5f;
    const float splits[] = {camera.near_plane, 0.067f * shadow_distance, 0.2f * shadow_distance,
                            0.467f * shadow_distance, shadow_distance};
    // The field's boxes lie in y [0, 1] (cubes and spheres of size 1 at y = 0.5).
    const glm::vec3 world_min(-world.side * 0.5f - 1.0f, 0.0f, -world.side - 1.0f);
    const glm::vec3 world_max(world.side * 0.5f + 1.0f, 1.0f, 1.0f);
    const glm::vec3 light_directions[] = {glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f)),
                                          glm::normalize(glm::vec3(-0.6f, -0.5f, -0.4f))};
    std::vector<render::DepthViewRequest> views;
    for (const glm::vec3& direction : light_directions) {
        // Only the orientation matters: the box is fitted in this space.
        const glm::mat4 light_view = glm::lookAt(glm::vec3(0.0f), direction, glm::vec3(0.0f, 1.0f, 0.0f));
        for (int c = 0; c < 4; ++c) {
            glm::vec3 lo(std::numeric_limits<float>::max());
            glm::vec3 hi(-std::numeric_limits<float>::max());
            for (const float d : {splits[c], splits[c + 1]}) {
                for (const float sx : {-1.0f, 1.0f}) {
                    for (const float sy : {-1.0f, 1.0f}) {
                        const glm::vec3 corner = eye + forward * d + right * (sx * d * tan_x) + up * (sy * d * tan_y);
                        const glm::vec3 p(light_view * glm::vec4(corner, 1.0f));
                        lo = glm::min(lo, p);
                        hi = glm::max(hi, p);
                    }
                }
            }
            // Toward the light (view space +z): as far as the nearest corner of the world's bounds.
            for (int k = 0; k < 8; ++k) {
                const glm::vec3 corner(k & 1 ? world_max.x : world_min.x, k & 2 ? world_max.y : world_min.y,
                                       k & 4 ? world_max.z : world_min.z);
                hi.z = std::max(hi.z, (light_view * glm::vec4(corner, 1.0f)).z);
            }
            render::DepthViewRequest view;
            view.view = light_view;
            // Looking down -z: near and far are distances, -hi.z and -lo.z. Vulkan's y points down.
            // (the whole y row: the offset flips with the scale)
            view.projection = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, -1.0f, 1.0f)) *
                              glm::orthoRH_ZO(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z);
            view.near_plane = -hi.z;
            view.far_plane = -lo.z;
            view.orthographic = true;
            view.size = 2048;
            view.layer = static_cast<std::uint32_t>(c);
            views.push_back(view);
        }
    }
    return views;
}

void run_frontend(benchmark::State& state, render::RenderingPath path, bool instancing, bool depth_views = false) {
    const int count = static_cast<int>(state.range(0));
    auto world = std::make_unique<BenchWorld>(count);
    render::PlanRequest request;
    request.camera = world->camera;
    request.view.path = path;
    request.view.pixel_light_count = 4;
    request.batching.instancing = instancing;
    if (depth_views) request.depth_views = shadow_cascades(*world, request.aspect);
    render::FramePlanner planner;
    render::FramePlan plan;
    // One untimed frame first: it grows every buffer (page faults); steady frames do not.
    planner.plan(world->registry, world->materials, world->meshes, request, plan);
    for (auto _ : state) {
        planner.plan(world->registry, world->materials, world->meshes, request, plan);
        benchmark::DoNotOptimize(plan.passes.data());
    }
    state.counters["per_renderable"] = benchmark::Counter(
        static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["visible"] = static_cast<double>(plan.stats.visible_objects);
    state.counters["draws"] = static_cast<double>(plan.draw_call_count());
    state.counters["batched_vertices"] = static_cast<double>(plan.batched_vertices.size());
    if (depth_views) {
        state.counters["views"] = static_cast<double>(plan.views.size());
        state.counters["depth_view_items"] = static_cast<double>(plan.stats.depth_view_items);
    }
}

void FrontendDeferred(benchmark::State& state) { run_frontend(state, render::RenderingPath::Deferred, true); }
void FrontendDeferredUnity(benchmark::State& state) { run_frontend(state, render::RenderingPath::Deferred, false); }
void FrontendForward(benchmark::State& state) { run_frontend(state, render::RenderingPath::Forward, true); }
void FrontendDeferredDepthViews(benchmark::State& state) {
    run_frontend(state, render::RenderingPath::Deferred, true, true);
}

void MemcpyComponents(benchmark::State& state) {
    const auto count = static_cast<std::size_t>(state.range(0));
    constexpr std::size_t bytes_per_renderable =
        sizeof(scene::Transform) + sizeof(scene::WorldTransform) + sizeof(scene::MeshRef) + sizeof(scene::MaterialRef);
    std::vector<unsigned char> source(count * bytes_per_renderable, 1), target(count * bytes_per_renderable);
    for (auto _ : state) {
        std::memcpy(target.data(), source.data(), source.size());
        benchmark::DoNotOptimize(target.data());
        benchmark::ClobberMemory();
    }
    state.counters["per_renderable"] = benchmark::Counter(
        static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["bytes_per_renderable"] = static_cast<double>(bytes_per_renderable);
}

} // namespace

BENCHMARK(FrontendDeferred)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(FrontendDeferredUnity)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(FrontendForward)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(FrontendDeferredDepthViews)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(MemcpyComponents)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
