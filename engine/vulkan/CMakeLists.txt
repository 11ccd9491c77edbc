# The only module that includes Vulkan headers.
add_library(engine_vulkan
  vk_common.cpp
  context.cpp
  resources.cpp
  pipelines.cpp
  swapchain.cpp
  textures.cpp
  draw_recorder.cpp
  forward_passes.cpp
  deferred_passes.cpp
  backend.cpp)
target_link_libraries(engine_vulkan
  PUBLIC engine_render engine_assets
  PRIVATE engine_platform Vulkan::Vulkan glfw engine_warnings)
target_compile_definitions(engine_vulkan PRIVATE ENGINE_DEFAULT_SHADER_DIR="${ENGINE_SHADER_OUTPUT_DIR}")
add_dependencies(engine_vulkan engine_shaders)
