add_library(engine_assets
  mesh_data.cpp
  primitives.cpp
  image_io.cpp)
target_link_libraries(engine_assets PUBLIC engine_core engine_scene glm::glm PRIVATE engine_warnings)
