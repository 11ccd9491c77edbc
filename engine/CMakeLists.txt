# One library target per module; the dependency order is the data flow:
# core <- ecs <- scene <- render (CPU frontend) <- vulkan (backend) ; platform (window) stands beside.
add_subdirectory(core)
add_subdirectory(ecs)
add_subdirectory(scene)
add_subdirectory(assets)
add_subdirectory(render)
add_subdirectory(platform)
add_subdirectory(vulkan)
