# GLSL -> SPIR-V with the glslang library (shader hot reload): no Vulkan, so its tests need no device.
# Debian 12's glslang config names Threads::Threads without finding it itself.
find_package(Threads REQUIRED)
find_package(glslang REQUIRED CONFIG)
add_library(engine_shader_compiler shader_compiler.cpp)
target_link_libraries(engine_shader_compiler
  PUBLIC engine_core
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
# Debian builds glslang without RTTI, so UBSan's vptr check (which needs its classes' typeinfo)
# cannot be compiled into the code that derives from them.
if(ENGINE_SANITIZE)
  target_compile_options(engine_shader_compiler PRIVATE -fno-sanitize=vptr)
endif()

# The only module that includes Vulkan headers. A feature is one file under features/ (found here
# by the glob: adding one needs no line in this file; frame_features.cpp lists them in pass order).
file(GLOB ENGINE_FEATURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/features/*.cpp)
add_library(engine_vulkan
  vk_common.cpp
  fault_injection.cpp
  device_profile.cpp
  context.cpp
  device_caps.cpp
  memory_ranges.cpp
  memory_allocator.cpp
  resources.cpp
  pipelines.cpp
  pipeline_library.cpp
  swapchain.cpp
  textures.cpp
  render_graph.cpp
  render_graph_access.cpp
  render_graph_barriers.cpp
  render_graph_bindings.cpp
  descriptors.cpp
  draw_recorder.cpp
  frame_features.cpp
  ${ENGINE_FEATURE_SOURCES}
  probe_maps.cpp
  probe_renderer.cpp
  forward_drawing.cpp
  depth_drawing.cpp
  deferred_pipelines.cpp
  ui_overlay.cpp
  backend.cpp
  gpu_scene.cpp
  presenter.cpp)
target_link_libraries(engine_vulkan
  PUBLIC engine_render engine_assets
  PRIVATE engine_shader_compiler engine_platform Vulkan::Vulkan glfw engine_imgui_backends)
add_dependencies(engine_vulkan engine_shaders)
# specialization_constants.h (spec_constants.hpp), generated with the shaders: from the build's
# folder here; an install puts it beside spec_constants.hpp, where its quoted #include finds it first.
target_include_directories(engine_vulkan PUBLIC $<BUILD_INTERFACE:${ENGINE_SHADER_INCLUDE_DIR}>)
# The device-fault hook (testing.hpp) and device profiles (device_profile.hpp) are built into every
# configuration but Release.
set_source_files_properties(fault_injection.cpp device_profile.cpp PROPERTIES
  COMPILE_DEFINITIONS "ENGINE_FAULT_INJECTION=$<IF:$<CONFIG:Release>,0,1>")

# ImGui's GLFW and Vulkan backends, compiled from libimgui-dev's copies (not vendored here). Only
# ui_overlay.cpp includes their headers.
if(NOT EXISTS ${IMGUI_BACKEND_DIR}/imgui_impl_vulkan.cpp)
  message(FATAL_ERROR "imgui_impl_vulkan.cpp not found in ${IMGUI_BACKEND_DIR} (Debian package libimgui-dev)")
endif()
add_library(engine_imgui_backends STATIC
  ${IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp
  ${IMGUI_BACKEND_DIR}/imgui_impl_vulkan.cpp)
target_link_libraries(engine_imgui_backends PUBLIC imgui_lib Vulkan::Vulkan glfw)
# Not our code: its warnings are not ours to fix (and must not fail a -Werror build).
target_compile_options(engine_imgui_backends PRIVATE -w)
set_target_properties(engine_imgui_backends PROPERTIES POSITION_INDEPENDENT_CODE ON)
