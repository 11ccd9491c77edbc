# ecs_bench: view iteration against a plain loop over std::vectors of the same data.
# Run it from an optimised build (Release or RelWithDebInfo): ./ecs_bench
find_package(benchmark REQUIRED)

add_executable(ecs_bench ecs_bench.cpp)
target_link_libraries(ecs_bench PRIVATE engine_ecs engine_warnings benchmark::benchmark)
