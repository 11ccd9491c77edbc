# engine_core: the few things every module needs (errors, asserts, logging, typed ids, data paths).
add_library(engine_core STATIC
  assert.cpp
  data_paths.cpp
  log.cpp
)
# Only data_paths.cpp sees the version, so changing it rebuilds one file.
set_source_files_properties(data_paths.cpp PROPERTIES COMPILE_DEFINITIONS ENGINE_VERSION="${PROJECT_VERSION}")

# Headers are included from the repository root ("engine/core/error.hpp") in the build, and from
# the install's include/ folder by other projects. The root is derived from this folder rather than
# PROJECT_SOURCE_DIR so the module builds the same inside a scratch project.
cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH engine_folder)
cmake_path(GET engine_folder PARENT_PATH engine_source_root)
target_include_directories(engine_core PUBLIC
  $<BUILD_INTERFACE:${engine_source_root}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

target_compile_features(engine_core PUBLIC cxx_std_20)
# Asserts are on in every build but Release, so the dev build (RelWithDebInfo) that tests run in
# checks them too.
target_compile_definitions(engine_core PUBLIC ENGINE_ENABLE_ASSERTS=$<IF:$<CONFIG:Release>,0,1>)
