# The demo: built-in scenes, the run loop and the frame report live in a library so the render
# tests drive exactly the code the demo runs; main.cpp only parses flags.
add_library(game_demo
  builtin_scenes.cpp
  demo_app.cpp
  frame_report.cpp)
target_include_directories(game_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(game_demo
  PUBLIC engine_render engine_scene engine_assets nlohmann_json::nlohmann_json
  PRIVATE engine_vulkan engine_platform engine_warnings)

add_executable(demo main.cpp)
target_link_libraries(demo PRIVATE game_demo engine_platform CLI11::CLI11 engine_warnings)
target_compile_definitions(demo PRIVATE ENGINE_VALIDATION_DEFAULT=$<IF:$<CONFIG:Release>,0,1>)
