# One library target per module; the dependency order is the data flow:
# core <- geometry, ecs <- scene <- render (CPU frontend) <- vulkan (backend); assets (files) <- vulkan;
# platform (window) stands beside.
# Each is also deferred_engine::<module> (the names another project gets from find_package).
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(ecs)
add_subdirectory(scene)
add_subdirectory(assets)
add_subdirectory(render)
add_subdirectory(platform)
add_subdirectory(vulkan)

foreach(module core geometry ecs scene assets render platform vulkan shader_compiler)
  set_target_properties(engine_${module} PROPERTIES EXPORT_NAME ${module})
  add_library(deferred_engine::${module} ALIAS engine_${module})
endforeach()
set_target_properties(engine_imgui_backends PROPERTIES EXPORT_NAME imgui_backends)
