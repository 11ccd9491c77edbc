# game_tests: the demo's controls and fly camera, plain C++ without a device.
add_executable(game_tests demo_controls_test.cpp fly_camera_test.cpp)
target_link_libraries(game_tests PRIVATE game_demo engine_test_support GTest::gtest_main)
gtest_discover_tests(game_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "unit")

if(NOT ENGINE_BUILD_DEVICE_TESTS)
  return()
endif()

# The demo in a window under Xvfb, driven by scripted key presses through the key handler.
add_executable(demo_window_tests demo_window_test.cpp)
target_link_libraries(demo_window_tests PRIVATE game_demo engine_test_support GTest::gtest_main)
add_test(NAME demo_window_tests COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh
                                        $<TARGET_FILE:demo_window_tests>)
set_tests_properties(demo_window_tests PROPERTIES LABELS "render;window" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Switches a headless run makes through the same handler: scene reloads, light counts, bad files.
add_executable(demo_switch_tests demo_switch_test.cpp)
target_link_libraries(demo_switch_tests PRIVATE game_demo engine_test_support GTest::gtest_main)
gtest_discover_tests(demo_switch_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# The demo's frame report (the fields tools read, draw counts per pass) and its frame debugger
# (--until-event) through its own run loop.
add_executable(demo_report_tests demo_report_test.cpp)
target_link_libraries(demo_report_tests PRIVATE game_demo engine_test_support GTest::gtest_main)
gtest_discover_tests(demo_report_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")
