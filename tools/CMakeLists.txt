# Command-line tools built with the engine (tools/dev and run-benchmarks are scripts beside them).
add_subdirectory(gltf_info)
add_subdirectory(make_scenes)
