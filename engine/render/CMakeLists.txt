add_library(engine_render
  frame_plan.cpp
  gpu_layouts.cpp
  debug_view.cpp
  frame_debugger.cpp
  frame_planner.cpp
  planner_lighting.cpp
  planner_decals.cpp
  planner_depth_views.cpp
  render_data.cpp
  extract.cpp
  forward_lights.cpp
  quality_tiers.cpp
  feature_settings.cpp
  culling.cpp
  shadow_cascades.cpp
  shadow_views.cpp
  shadow_plan.cpp
  light_volumes.cpp
  probe_capture.cpp
  sky_ambient.cpp
  reflection_probes.cpp
  sort_key.cpp
  batching.cpp
  validate_plan.cpp)
# Meshes come from engine_geometry alone: the frontend never links the file loaders (tinygltf,
# Draco, JSON).
target_link_libraries(engine_render PUBLIC engine_geometry engine_scene engine_ecs glm::glm)
