# Scene files: the writer, instantiation, and the built-in scenes against their committed files
# under assets/scenes and against the scenes the engine's tests make without the game
# (tests/support/test_scenes.hpp); no device needed.
add_executable(scene_files_tests
  world_compare.cpp
  scene_instantiate_test.cpp
  gltf_writer_test.cpp
  scene_files_test.cpp)
target_link_libraries(scene_files_tests
  PRIVATE game_scenes engine_test_scenes engine_assets engine_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(scene_files_tests DISCOVERY_MODE PRE_TEST)
