# ecs_bench: view iteration against a plain loop over std::vectors of the same data.
# Run it from an optimised build (Release or RelWithDebInfo): ./ecs_bench
find_package(benchmark REQUIRED)

add_executable(ecs_bench ecs_bench.cpp)
target_link_libraries(ecs_bench PRIVATE engine_ecs benchmark::benchmark)

# sort_bench: radix_sort and build_draws at 100k items against std::sort and a memcpy of the component bytes.
add_executable(sort_bench sort_bench.cpp)
target_link_libraries(sort_bench PRIVATE engine_render benchmark::benchmark)

# frontend_bench: the whole CPU frontend at 1k/10k/100k renderables with 64 lights, next to a memcpy.
add_executable(frontend_bench frontend_bench.cpp)
target_link_libraries(frontend_bench PRIVATE engine_render benchmark::benchmark)

# long_run: 10,000 frames of the demo with scripted switching; resident memory and live Vulkan
# objects sampled every 100 frames (tools/run-benchmarks runs it; README "Reliability").
add_executable(long_run long_run.cpp)
target_link_libraries(long_run PRIVATE game_demo nlohmann_json::nlohmann_json)
