# The built-in scenes on their own (code, and the files under assets/scenes): tools/make_scenes and
# the scene tests use them without Vulkan. The files are found through engine/core/data_paths.hpp.
add_library(game_scenes builtin_scenes.cpp)
target_include_directories(game_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(game_scenes PUBLIC engine_render engine_scene engine_assets)

add_subdirectory(editor)

# The demo: the run loop and the frame report live in a library so the render tests drive exactly
# the code the demo runs; main.cpp only parses flags.
add_library(game_demo
  demo_app.cpp
  demo_controls.cpp
  demo_panel.cpp
  editor/editor_panels.cpp
  fly_camera.cpp
  frame_report.cpp)
target_include_directories(game_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(game_demo
  PUBLIC game_scenes game_editor engine_render engine_scene engine_assets nlohmann_json::nlohmann_json
  PRIVATE engine_vulkan engine_platform imgui_lib)

add_executable(demo main.cpp)
target_link_libraries(demo PRIVATE game_demo engine_platform CLI11::CLI11)
target_compile_definitions(demo PRIVATE ENGINE_VALIDATION_DEFAULT=$<IF:$<CONFIG:Release>,0,1>)
