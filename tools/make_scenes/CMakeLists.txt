# make-scenes: writes the built-in scenes (game/builtin_scenes.cpp) to assets/scenes as glTF.
# Built as build/tools/make-scenes, beside the other tools.
add_executable(make_scenes main.cpp)
set_target_properties(make_scenes PROPERTIES OUTPUT_NAME make-scenes RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
target_link_libraries(make_scenes PRIVATE game_scenes engine_assets CLI11::CLI11)
