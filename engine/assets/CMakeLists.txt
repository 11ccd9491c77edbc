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
  ${CMAKE_CURRENT_SOURCE_DIR}/texture_compression.cpp
  CACHE INTERNAL "The glTF loader's sources")
# And the procedural stand-in textures (panel_textures: colour and normal maps a scene makes at load).
add_library(engine_assets ${ENGINE_GLTF_SOURCES} panel_textures.cpp)
# Two faults of stb_image (compiled into image_io.cpp) that fuzz_image_decode found and that no check
# before stb can prevent, both undefined by the letter and harmless in fact, and not ours to change:
# it copies zero bytes from a null pointer on a PNG's empty first IDAT chunk, and on a corrupt JPEG
# its bit reader shifts a byte by 32 (x86 masks the count; only the garbage pixels of a file that
# is garbage anyway depend on it). The sanitizer build lets those two checks pass in that one file.
if(ENGINE_SANITIZE)
  set_source_files_properties(image_io.cpp PROPERTIES COMPILE_OPTIONS
                              "-fno-sanitize=nonnull-attribute;-fno-sanitize=shift-exponent")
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
