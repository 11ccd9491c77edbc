// The whole CPU frontend (extract, cull, classify, sort, batch, light volumes, probes, passes) at
// 1k, 10k and 100k renderables with 64 point lights, on one core, next to a memcpy of the same
// component bytes (Transform, WorldTransform, MeshRef, MaterialRef: 136 bytes a renderable) in
// the same run. `per_renderable` is the time per renderable; compare the two as a ratio.
//
//   FrontendDeferred/N      the deferred path, instancing on (the default)
//   FrontendDeferredUnity/N the deferred path, instancing off (Unity's dynamic batching only)
//   FrontendForward/N       the forward path: per-object light selection and additive draws
//   MemcpyComponents/N      the yardstick
#include <benchmark/benchmark.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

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

    explicit BenchWorld(int count) {
        std::mt19937 random(1234);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        const float side = std::sqrt(static_cast<float>(count)) * 1.5f;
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

void run_frontend(benchmark::State& state, render::RenderingPath path, bool instancing) {
    const int count = static_cast<int>(state.range(0));
    auto world = std::make_unique<BenchWorld>(count);
    render::PlanRequest request;
    request.camera = world->camera;
    request.view.path = path;
    request.view.pixel_light_count = 4;
    request.batching.instancing = instancing;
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
}

void FrontendDeferred(benchmark::State& state) { run_frontend(state, render::RenderingPath::Deferred, true); }
void FrontendDeferredUnity(benchmark::State& state) { run_frontend(state, render::RenderingPath::Deferred, false); }
void FrontendForward(benchmark::State& state) { run_frontend(state, render::RenderingPath::Forward, true); }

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
BENCHMARK(MemcpyComponents)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
