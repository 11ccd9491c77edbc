# Shared test helpers: golden-image comparison and the paths tests read and write.
add_library(engine_test_support golden_image.cpp)
target_include_directories(engine_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine_test_support PUBLIC engine_assets GTest::gtest)
target_compile_definitions(engine_test_support PUBLIC
  ENGINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ENGINE_TEST_OUTPUT_DIR="${ENGINE_TEST_OUTPUT_DIR}")

# The built-in scenes as the engine's tests load them, from engine libraries only (no game/, no
# device): the stored scene files, the scenes the game makes in code (test_scenes.hpp says how).
add_library(engine_test_scenes test_scenes.cpp peer_scene.cpp)
target_link_libraries(engine_test_scenes PUBLIC engine_test_support engine_assets engine_render engine_scene)

if(ENGINE_BUILD_DEVICE_TESTS)
  # The engine's render harness: a test scene rendered headless as the demo's run loop renders it,
  # with engine libraries only (render_harness.hpp).
  add_library(engine_render_harness render_harness.cpp)
  target_link_libraries(engine_render_harness PUBLIC engine_test_scenes engine_vulkan engine_render engine_scene)
endif()
