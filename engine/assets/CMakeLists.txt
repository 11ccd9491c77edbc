# The glTF loader is gltf_loader.cpp (load_gltf, tinygltf's implementation) and the reader's files
# under gltf/, split at its seams behind gltf/reader.hpp. ENGINE_GLTF_SOURCES is also what the
# sanitizer build of tests/assets compiles.
set(ENGINE_GLTF_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf/helpers.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf/container.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf/accessors.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf/meshes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf/materials.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf/nodes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mipmaps.cpp
  CACHE INTERNAL "The glTF loader's sources")
add_library(engine_assets ${ENGINE_GLTF_SOURCES})
# stb_image (compiled into image_io.cpp) copies zero bytes from a null pointer on a PNG's empty first
# IDAT chunk: undefined by the letter of memcpy's contract, harmless in fact, and not ours to change.
# The sanitizer build lets that one check pass in that one file (fuzz_image_decode found it).
if(ENGINE_SANITIZE)
  set_source_files_properties(image_io.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
endif()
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
