// How much a registry view costs over a plain loop, per entity, for the common "integrate
// velocity into position" system. The counter `per_entity` is the time per entity (shown as ns
// with an "n" suffix).
//
//   PlainVectors     two std::vectors, one index: the lower bound
//   ViewEach         registry.view<Position, const Velocity>().each(...), every entity has both
//   ViewRangeFor     the same through range-for
//   ViewEachHalf     100k Positions, 50k of them with a Velocity (every other entity): the view
//                    walks the 50k Velocities and looks each up in Positions; per entity visited
//   StorageSpans     the dense spans of one storage, no view: what a single-type view reduces to

#include "engine/ecs/registry.hpp"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

namespace {

using engine::ecs::Entity;
using engine::ecs::Registry;

struct Position {
    float x = 0, y = 0, z = 0;
};
struct Velocity {
    float x = 0, y = 0, z = 0;
};

constexpr std::size_t entity_count = 100'000;
constexpr float time_step = 1.0f / 60.0f;

void integrate(Position& position, const Velocity& velocity) {
    position.x += velocity.x * time_step;
    position.y += velocity.y * time_step;
    position.z += velocity.z * time_step;
}

Velocity velocity_of(std::size_t i) {
    const float f = static_cast<float>(i % 97);
    return {f, -f, 0.5f * f};
}

void report_per_entity(benchmark::State& state, std::size_t visited) {
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(visited));
    state.counters["per_entity"] = benchmark::Counter(
        static_cast<double>(visited), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

Registry make_registry(std::size_t velocity_every) {
    Registry registry;
    registry.reserve(entity_count);
    for (std::size_t i = 0; i < entity_count; ++i) {
        const Entity entity = registry.create();
        registry.emplace<Position>(entity);
        if (i % velocity_every == 0) registry.emplace<Velocity>(entity, velocity_of(i));
    }
    return registry;
}

void PlainVectors(benchmark::State& state) {
    std::vector<Position> positions(entity_count);
    std::vector<Velocity> velocities(entity_count);
    for (std::size_t i = 0; i < entity_count; ++i) velocities[i] = velocity_of(i);
    for (auto _ : state) {
        for (std::size_t i = 0; i < entity_count; ++i) integrate(positions[i], velocities[i]);
        benchmark::DoNotOptimize(positions.data());
        benchmark::ClobberMemory();
    }
    report_per_entity(state, entity_count);
}

void ViewEach(benchmark::State& state) {
    Registry registry = make_registry(1);
    const auto view = registry.view<Position, const Velocity>();
    for (auto _ : state) {
        view.each([](Position& position, const Velocity& velocity) { integrate(position, velocity); });
        benchmark::ClobberMemory();
    }
    report_per_entity(state, entity_count);
}

void ViewRangeFor(benchmark::State& state) {
    Registry registry = make_registry(1);
    const auto view = registry.view<Position, const Velocity>();
    for (auto _ : state) {
        for (auto [entity, position, velocity] : view) integrate(position, velocity);
        benchmark::ClobberMemory();
    }
    report_per_entity(state, entity_count);
}

void ViewEachHalf(benchmark::State& state) {
    Registry registry = make_registry(2);
    const auto view = registry.view<Position, const Velocity>();
    for (auto _ : state) {
        view.each([](Position& position, const Velocity& velocity) { integrate(position, velocity); });
        benchmark::ClobberMemory();
    }
    report_per_entity(state, entity_count / 2);
}

void StorageSpans(benchmark::State& state) {
    Registry registry = make_registry(1);
    const std::span<Position> positions = registry.storage<Position>().components();
    for (auto _ : state) {
        for (Position& position : positions) position.x += time_step;
        benchmark::ClobberMemory();
    }
    report_per_entity(state, entity_count);
}

BENCHMARK(PlainVectors);
BENCHMARK(ViewEach);
BENCHMARK(ViewRangeFor);
BENCHMARK(ViewEachHalf);
BENCHMARK(StorageSpans);

} // namespace

BENCHMARK_MAIN();
