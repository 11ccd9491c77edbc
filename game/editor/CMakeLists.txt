# The scene editor's model (game/editor/README.md): fields, commands with undo, picking, save and
# the --edit script. Plain C++ without a device or a window; the demo's panel and run loop drive it.
add_library(game_editor
  edit_script.cpp
  entity_fields.cpp
  gizmo.cpp
  picking.cpp
  scene_editor.cpp
  scene_file.cpp)
target_include_directories(game_editor PUBLIC ${PROJECT_SOURCE_DIR}/game)
target_link_libraries(game_editor PUBLIC game_scenes engine_scene engine_assets nlohmann_json::nlohmann_json)
