# gltf-info FILE: what the glTF loader makes of a scene file (build/tools/gltf-info).
add_executable(gltf_info main.cpp)
target_link_libraries(gltf_info PRIVATE engine_assets CLI11::CLI11)
set_target_properties(gltf_info PROPERTIES
  OUTPUT_NAME gltf-info
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
