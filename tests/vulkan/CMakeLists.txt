add_executable(vulkan_tests backend_tests.cpp)
target_link_libraries(vulkan_tests PRIVATE engine_vulkan engine_test_support GTest::gtest_main engine_warnings)
gtest_discover_tests(vulkan_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render")

# Window + swapchain under a private Xvfb display.
add_executable(window_tests window_tests.cpp)
target_link_libraries(window_tests PRIVATE engine_vulkan engine_platform imgui_lib GTest::gtest_main engine_warnings)
add_test(NAME window_tests COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh $<TARGET_FILE:window_tests>)
set_tests_properties(window_tests PROPERTIES LABELS "render;window")

# The demo binary in a window: 30 frames with the panel while scripted keys (the key handler's own
# path) switch tier, path and view, an F12 screenshot, exit 0 with no validation errors.
# tests/game/demo_window_test.cpp checks the same run's report and images.
add_test(NAME demo_window_30_frames
         COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh $<TARGET_FILE:demo> --frames 30 --size 320x180
                 --script "F1@3,F4@6,V@9,F3@12,H@15,R@18,F4@21,F12@29" --screenshot-dir ${ENGINE_TEST_OUTPUT_DIR}
                 --screenshot ${ENGINE_TEST_OUTPUT_DIR}/demo_window.png)
set_tests_properties(demo_window_30_frames PROPERTIES LABELS "render;window")
