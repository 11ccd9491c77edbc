add_library(engine_assets
  image_io.cpp
  mipmaps.cpp
  gltf_loader.cpp)
target_link_libraries(engine_assets PUBLIC engine_core engine_geometry engine_scene glm::glm)

# glTF: tinygltf is header-only here and compiled into gltf_loader.cpp alone. Debian's TinyGLTF
# package config would link its prebuilt libtinygltf.so (with its own stb and default file hooks),
# so only the header is used. Draco decodes KHR_draco_mesh_compression.
find_path(ENGINE_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_package(draco CONFIG REQUIRED)
target_include_directories(engine_assets SYSTEM PRIVATE ${ENGINE_TINYGLTF_INCLUDE_DIR})
target_link_libraries(engine_assets PRIVATE draco::draco nlohmann_json::nlohmann_json)

# Scene instantiation and the glTF writer (game/builtin_scenes, tools/make_scenes); the writer uses
# nlohmann::json too.
target_sources(engine_assets PRIVATE texture_library.cpp geometry_index.cpp scene_instantiate.cpp gltf_writer.cpp)
