# engine_core: the few things every module needs (errors, asserts, logging, typed ids).
add_library(engine_core STATIC
  assert.cpp
  log.cpp
)

# Headers are included from the repository root ("engine/core/error.hpp"). The root is derived from
# this folder rather than PROJECT_SOURCE_DIR so the module builds the same inside a scratch project.
cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH engine_folder)
cmake_path(GET engine_folder PARENT_PATH engine_source_root)
target_include_directories(engine_core PUBLIC ${engine_source_root})

target_compile_features(engine_core PUBLIC cxx_std_20)
target_link_libraries(engine_core PRIVATE engine_warnings)
# Asserts are on in every build but Release, so the dev build (RelWithDebInfo) that tests run in
# checks them too.
target_compile_definitions(engine_core PUBLIC ENGINE_ENABLE_ASSERTS=$<IF:$<CONFIG:Release>,0,1>)
