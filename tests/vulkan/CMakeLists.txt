# The glslang-library compiler and the shader folder watcher: CPU only, no device.
add_executable(shader_compiler_tests shader_compiler_tests.cpp)
target_link_libraries(shader_compiler_tests
  PRIVATE engine_shader_compiler engine_test_support GTest::gtest_main)
target_compile_definitions(shader_compiler_tests PRIVATE ENGINE_SHADER_OUTPUT_DIR="${ENGINE_SHADER_OUTPUT_DIR}"
                                                     ENGINE_SHADER_INCLUDE_DIR="${ENGINE_SHADER_INCLUDE_DIR}")
add_dependencies(shader_compiler_tests engine_shaders)
gtest_discover_tests(shader_compiler_tests DISCOVERY_MODE PRE_TEST)

# The pipeline cache's key (equality and hash of PipelineDesc), the built shaders' constant ids
# against the list's, and the pipeline library's typed keys: no device.
add_executable(pipeline_cache_tests pipeline_cache_tests.cpp pipeline_library_tests.cpp)
target_link_libraries(pipeline_cache_tests PRIVATE engine_vulkan Vulkan::Vulkan GTest::gtest_main)
target_compile_definitions(pipeline_cache_tests PRIVATE ENGINE_SHADER_OUTPUT_DIR="${ENGINE_SHADER_OUTPUT_DIR}")
gtest_discover_tests(pipeline_cache_tests DISCOVERY_MODE PRE_TEST)

# The render graph's pass order and barrier derivation (plain data), the device memory
# allocator's range bookkeeping and the device profiles' files: no device.
add_executable(render_graph_tests render_graph_test.cpp frame_declaration_test.cpp device_quirks_test.cpp
                                  memory_ranges_test.cpp device_profile_test.cpp)
target_link_libraries(render_graph_tests PRIVATE engine_vulkan engine_test_support Vulkan::Vulkan GTest::gtest_main)
gtest_discover_tests(render_graph_tests DISCOVERY_MODE PRE_TEST)

if(NOT ENGINE_BUILD_DEVICE_TESTS)
  return()
endif()

add_executable(vulkan_tests backend_tests.cpp)
target_link_libraries(vulkan_tests PRIVATE engine_vulkan engine_test_support GTest::gtest_main)
gtest_discover_tests(vulkan_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Window + swapchain under a private Xvfb display.
add_executable(window_tests window_tests.cpp)
target_link_libraries(window_tests PRIVATE engine_vulkan engine_platform imgui_lib GTest::gtest_main)
add_test(NAME window_tests COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh $<TARGET_FILE:window_tests>)
set_tests_properties(window_tests PROPERTIES LABELS "render;window" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# The demo binary in a window: 30 frames with the panel while scripted keys (the key handler's own
# path) switch tier, path and view, an F12 screenshot, exit 0 with no validation errors.
# tests/game/demo_window_test.cpp checks the same run's report and images.
add_test(NAME demo_window_30_frames
         COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh $<TARGET_FILE:demo> --frames 30 --size 320x180
                 --script "F1@3,F4@6,V@9,F3@12,H@15,R@18,F4@21,F12@29" --screenshot-dir ${ENGINE_TEST_OUTPUT_DIR}
                 --screenshot ${ENGINE_TEST_OUTPUT_DIR}/demo_window.png)
set_tests_properties(demo_window_30_frames PROPERTIES LABELS "render;window" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Shader hot reload on the device: edited, broken and included shaders in a copy of shaders/.
add_executable(shader_reload_tests shader_reload_tests.cpp)
target_link_libraries(shader_reload_tests PRIVATE engine_vulkan engine_test_support GTest::gtest_main)
gtest_discover_tests(shader_reload_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Every settings switch back and forth 100 times: nothing grows, nothing is left at teardown.
add_executable(switching_leak_tests switching_leak_tests.cpp)
target_link_libraries(switching_leak_tests
  PRIVATE engine_vulkan engine_test_scenes engine_scene engine_test_support GTest::gtest_main)
gtest_discover_tests(switching_leak_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")
