// The frontend's sort and batch steps at 100k renderables, one core. The counter `per_item` is the
// time per draw item (shown as ns with an "n" suffix); the budget for the whole frontend is 20 ns per
// renderable and 3x a memcpy of the component bytes (MemcpyComponents).
//
//   RadixSortRandom      radix_sort, random 64-bit keys: all six digit passes
//   RadixSortRealistic   radix_sort, keys from make_sort_key (3 passes queued one after another,
//                        40 materials, 8 meshes, a third transparent)
//   RadixSortPresorted   radix_sort on sorted keys: the early-out scan
//   StdSortRandom        std::sort by key on the same random keys (not stable)
//   StdSortPresorted     std::sort by key on sorted keys
//   MakeSortKeys         make_draw_item for every renderable
//   BuildDrawsInstanced  build_draws over 100k cubes in key order, instancing on: one instanced draw
//   BuildDrawsInstancedScattered  the same items shuffled: objects read in random memory order
//   BuildDrawsDynamic    the ordered cubes, instancing off (deferred): CPU-transformed dynamic batches
//   MemcpyComponents     memcpy of the RenderableSoa's bytes (97 per renderable): the yardstick

#include "engine/geometry/primitives.hpp"
#include "engine/render/batching.hpp"
#include "engine/render/sort_key.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace {

using namespace engine;
using namespace engine::render;

constexpr std::size_t item_count = 100'000;

void report_per_item(benchmark::State& state, std::size_t items) {
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(items));
    state.counters["per_item"] = benchmark::Counter(
        static_cast<double>(items), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

std::vector<DrawItem> random_items() {
    std::mt19937_64 rng(1);
    std::vector<DrawItem> items(item_count);
    for (std::size_t i = 0; i < item_count; ++i) items[i] = {rng(), static_cast<std::uint32_t>(i), kNoLight};
    return items;
}

SortKeyFields realistic_fields(std::mt19937& rng, std::uint32_t i) {
    static constexpr PassId passes[] = {PassId::Shadows, PassId::GBuffer, PassId::Transparent};
    SortKeyFields f;
    f.pass = passes[i * 3 / item_count]; // queued pass by pass, as a planner does
    f.queue = f.pass == PassId::Transparent ? RenderQueue::Transparent : RenderQueue::Opaque;
    f.material = rng() % 40;
    f.mesh = rng() % 8;
    f.mirrored = rng() % 50 == 0;
    f.view_depth = static_cast<float>(rng() % 100'000) * 0.01f;
    f.far_plane = 1000.0f;
    return f;
}

std::vector<DrawItem> realistic_items() {
    std::mt19937 rng(2);
    std::vector<DrawItem> items(item_count);
    for (std::uint32_t i = 0; i < item_count; ++i) items[i] = make_draw_item(realistic_fields(rng, i), i);
    return items;
}

void sort_each_iteration(benchmark::State& state, const std::vector<DrawItem>& input) {
    std::vector<DrawItem> items = input;
    SortScratch scratch;
    scratch.items.resize(input.size());
    for (auto _ : state) {
        state.PauseTiming();
        std::copy(input.begin(), input.end(), items.begin());
        state.ResumeTiming();
        benchmark::DoNotOptimize(radix_sort(items, scratch));
        benchmark::ClobberMemory();
    }
    report_per_item(state, input.size());
}

void std_sort_each_iteration(benchmark::State& state, const std::vector<DrawItem>& input) {
    std::vector<DrawItem> items = input;
    for (auto _ : state) {
        state.PauseTiming();
        std::copy(input.begin(), input.end(), items.begin());
        state.ResumeTiming();
        std::sort(items.begin(), items.end(), [](const DrawItem& a, const DrawItem& b) { return a.key < b.key; });
        benchmark::ClobberMemory();
    }
    report_per_item(state, input.size());
}

std::vector<DrawItem> sorted(std::vector<DrawItem> items) {
    SortScratch scratch;
    radix_sort(items, scratch);
    return items;
}

void RadixSortRandom(benchmark::State& state) { sort_each_iteration(state, random_items()); }
void RadixSortRealistic(benchmark::State& state) { sort_each_iteration(state, realistic_items()); }
void RadixSortPresorted(benchmark::State& state) { sort_each_iteration(state, sorted(random_items())); }
void StdSortRandom(benchmark::State& state) { std_sort_each_iteration(state, random_items()); }
void StdSortPresorted(benchmark::State& state) { std_sort_each_iteration(state, sorted(random_items())); }

void MakeSortKeys(benchmark::State& state) {
    std::mt19937 rng(3);
    std::vector<SortKeyFields> fields;
    for (std::uint32_t i = 0; i < item_count; ++i) fields.push_back(realistic_fields(rng, i));
    std::vector<DrawItem> items;
    items.reserve(item_count);
    for (auto _ : state) {
        items.clear();
        for (std::uint32_t i = 0; i < item_count; ++i) items.push_back(make_draw_item(fields[i], i));
        benchmark::DoNotOptimize(items.data());
        benchmark::ClobberMemory();
    }
    report_per_item(state, item_count);
}

// 100k cubes in a grid, one material, keyed by depth along -Z and sorted as the planner would.
struct CubeField {
    RenderableSoa renderables;
    std::vector<ObjectGpu> objects; // one per renderable, as extraction writes them
    geometry::MeshLibrary meshes;
    std::vector<std::uint8_t> attributes{3};
    std::vector<DrawItem> items;

    explicit CubeField(bool scattered = false) {
        meshes.add(geometry::make_cube());
        renderables.reserve(item_count);
        for (std::uint32_t i = 0; i < item_count; ++i) {
            const glm::vec3 position(static_cast<float>(i % 316) * 2.0f, 0.0f, -static_cast<float>(i / 316) * 2.0f);
            objects.push_back(
                make_object_gpu(glm::rotate(glm::translate(glm::mat4(1.0f), position),
                                            0.01f * static_cast<float>(i % 97), glm::vec3(0.0f, 1.0f, 0.0f)),
                                0));
            renderables.world_bounds.push_back({});
            renderables.mesh.push_back(0);
            renderables.material.push_back(0);
            renderables.mirrored.push_back(0);
            SortKeyFields f;
            f.pass = PassId::GBuffer;
            f.view_depth = -position.z;
            items.push_back(make_draw_item(f, i));
        }
        items = sorted(std::move(items));
        // Key order unrelated to memory order: every object read is a cache miss somewhere else.
        if (scattered) std::shuffle(items.begin(), items.end(), std::mt19937(4));
    }
};

void build_each_iteration(benchmark::State& state, const BatchingSettings& settings, bool scattered = false) {
    const CubeField field(scattered);
    std::vector<DrawCommand> draws;
    std::vector<ObjectGpu> objects = field.objects;
    std::vector<std::uint32_t> instances;
    std::vector<geometry::Vertex> vertices;
    std::vector<std::uint32_t> indices;
    const BatchingInputs inputs{field.renderables, field.meshes, field.attributes, {}};
    // One frame before timing: what is measured is a steady frame, whose arrays already have their capacity.
    BatchOutput warm_up{draws, objects, instances, vertices, indices};
    build_draws(field.items, inputs, settings, warm_up);
    for (auto _ : state) {
        // Cleared, not freed: the frame after the first allocates nothing.
        draws.clear();
        objects.resize(field.objects.size()); // the renderables' own objects stay
        instances.clear();
        vertices.clear();
        indices.clear();
        BatchOutput out{draws, objects, instances, vertices, indices};
        build_draws(field.items, inputs, settings, out);
        benchmark::DoNotOptimize(instances.data());
        benchmark::ClobberMemory();
    }
    state.counters["draws"] = static_cast<double>(draws.size());
    report_per_item(state, item_count);
}

void BuildDrawsInstanced(benchmark::State& state) { build_each_iteration(state, {true, true}); }
void BuildDrawsInstancedScattered(benchmark::State& state) { build_each_iteration(state, {true, true}, true); }
void BuildDrawsDynamic(benchmark::State& state) { build_each_iteration(state, {true, false}); }

void MemcpyComponents(benchmark::State& state) {
    constexpr std::size_t bytes_per_renderable = sizeof(glm::mat4) + sizeof(scene::Bounds) + 4 + 4 + 1;
    std::vector<unsigned char> source(item_count * bytes_per_renderable, 1);
    std::vector<unsigned char> target(source.size());
    for (auto _ : state) {
        std::memcpy(target.data(), source.data(), source.size());
        benchmark::DoNotOptimize(target.data());
        benchmark::ClobberMemory();
    }
    report_per_item(state, item_count);
}

BENCHMARK(RadixSortRandom)->Unit(benchmark::kMicrosecond);
BENCHMARK(RadixSortRealistic)->Unit(benchmark::kMicrosecond);
BENCHMARK(RadixSortPresorted)->Unit(benchmark::kMicrosecond);
BENCHMARK(StdSortRandom)->Unit(benchmark::kMicrosecond);
BENCHMARK(StdSortPresorted)->Unit(benchmark::kMicrosecond);
BENCHMARK(MakeSortKeys)->Unit(benchmark::kMicrosecond);
BENCHMARK(BuildDrawsInstanced)->Unit(benchmark::kMicrosecond);
BENCHMARK(BuildDrawsInstancedScattered)->Unit(benchmark::kMicrosecond);
BENCHMARK(BuildDrawsDynamic)->Unit(benchmark::kMicrosecond);
BENCHMARK(MemcpyComponents)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
