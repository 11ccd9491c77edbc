# engine_scene: plain-data scene components (transform, mesh, material, light, probe, camera) and
# the systems that derive data from them (world transforms, bounds, camera matrices).
add_library(engine_scene STATIC
  bounds.cpp
  camera.cpp
  decal.cpp
  framing_camera.cpp
  light.cpp
  material.cpp
  reflection_probe.cpp
  transform.cpp
  transform_system.cpp
)
target_link_libraries(engine_scene
  PUBLIC engine_ecs glm::glm
)
