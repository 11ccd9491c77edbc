# game_tests: the demo's controls, feature settings (ImGui without a renderer) and fly camera, plain
# C++ without a device.
add_executable(game_tests demo_controls_test.cpp demo_feature_settings_test.cpp editor_test.cpp fly_camera_test.cpp)
target_link_libraries(game_tests PRIVATE game_demo engine_test_support imgui_lib GTest::gtest_main)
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

# The demo binary itself: a bad flag is a clear message and exit code 2, never a crash.
foreach(bad_flags "--size;banana" "--size;65536x65536" "--path;sideways" "--tier;7" "--frames;0" "--scene;no-such-scene;--headless" "--no-such-flag"
                  "--ui;maybe" "--set;no.such=1" "--set;missing-equals" "--headless;--script;Z@3" "--headless;--script;F12@0;--screenshot-dir;/nonexistent/shots")
  string(REPLACE ";" "_" test_suffix "${bad_flags}")
  string(REGEX REPLACE "[^A-Za-z0-9_]" "" test_suffix "${test_suffix}")
  add_test(NAME demo_cli_rejects${test_suffix}
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> "-DARGS=${bad_flags}" -DEXPECTED_EXIT=2
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endforeach()

# Device faults (engine/vulkan/testing.hpp) in the demo's own process: every fifth allocation up to
# the first frame's targets (39-44 are the frame-size ones at tier 2, 53 the last), submits and fence waits of uploads
# and of frames, a present in a window. Each must be exit code 3 with the VkResult named, no
# validation error, nothing written.
set(demo_fault_args --frames 8 --size 160x90 --scene demo)
foreach(set_of_faults
    "allocations=allocation:out-of-device-memory:0,allocation:out-of-device-memory:5,allocation:out-of-device-memory:10,allocation:out-of-device-memory:15,allocation:out-of-device-memory:20,allocation:out-of-device-memory:25,allocation:out-of-device-memory:30,allocation:out-of-device-memory:35,allocation:out-of-device-memory:40,allocation:out-of-device-memory:45,allocation:out-of-device-memory:42,allocation:out-of-device-memory:50,allocation:out-of-device-memory:53"
    "submits=submit:device-lost:0,submit:device-lost:6,submit:device-lost:12,submit:device-lost:16,submit:device-lost:19,submit:out-of-device-memory:17"
    "fence_waits=fence-wait:device-lost:0,fence-wait:device-lost:8,fence-wait:device-lost:14,fence-wait:device-lost:18")
  string(REGEX REPLACE "=.*" "" name "${set_of_faults}")
  string(REGEX REPLACE ".*=" "" faults "${set_of_faults}")
  add_test(NAME demo_device_faults_${name}
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> -DFAULTS=${faults} -DOUT_DIR=${ENGINE_TEST_OUTPUT_DIR}
                   "-DARGS=--headless;${demo_fault_args}" -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_fault_runs.cmake)
  set_tests_properties(demo_device_faults_${name} PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 600)
endforeach()
# The vendors' best practices (issue 27): every built-in scene, forward, deferred, tiled and tier 3,
# no warning outside engine/vulkan/README.md's allow-list, and none at all with plain validation.
# best_practices_scene_list checks that this list is the demo's own (--help).
set(best_practices_scenes demo shadows spotlights reflections mixed transparent manylights decals peer
                          reflections-inside-sharp reflections-middle-short reflections-one-probe empty)
foreach(scene IN LISTS best_practices_scenes)
  add_test(NAME best_practices_${scene}
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> -DSCENE=${scene} -DOUT_DIR=${ENGINE_TEST_OUTPUT_DIR}
                   -DALLOW_LIST=${PROJECT_SOURCE_DIR}/engine/vulkan/README.md
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/best_practices.cmake)
  set_tests_properties(best_practices_${scene} PROPERTIES LABELS "render" TIMEOUT 600)
endforeach()
string(REPLACE ";" " " best_practices_scene_words "${best_practices_scenes}")
add_test(NAME best_practices_scene_list COMMAND $<TARGET_FILE:demo> --help)
set_tests_properties(best_practices_scene_list PROPERTIES LABELS "render"
                     PASS_REGULAR_EXPRESSION "Scenes \\(--scene\\):\n  ${best_practices_scene_words}\n")

# Devices unlike lavapipe (issue 27): each profile of tests/data/device_profiles takes effect in the
# demo's report (device_profile_applied.cmake) and the golden scenes render under it within their
# tolerance (tests/render/CMakeLists.txt, device_profile_goldens_*).
set(device_profile_expectations
    "discrete-no-host-visible-device-local|deviceLimits.hostVisibleDeviceLocal=OFF"
    "windows-limits|deviceLimits.minUniformBufferOffsetAlignment=256&deviceLimits.maxMemoryAllocationCount=4096"
    "no-d24s8|deviceLimits.depthStencilFormat=D32_SFLOAT_S8_UINT"
    "no-d32s8|deviceLimits.depthStencilFormat=D24_UNORM_S8_UINT"
    "no-r11g11b10f-storage|hdrFormat=rgba16f&hdrFormatFallbackReason|--hdr&on&--hdr-format&r11g11b10f"
    "no-timestamps|deviceLimits.timestampValidBits=0&timings.gpuFrameMs="
    "msaa-1-2-4-8|deviceLimits.msaaSamples.0=1"
    "small-limits|deviceLimits.maxPushConstantsSize=128&deviceLimits.maxImageDimension2D=8192")
foreach(entry IN LISTS device_profile_expectations)
  # profile|expectations|demo flags (the last two &-separated, the flags optional)
  string(REGEX MATCH "^([^|]*)\\|([^|]*)(\\|(.*))?$" matched "${entry}")
  set(profile "${CMAKE_MATCH_1}")
  string(REPLACE "&" ";" expect "${CMAKE_MATCH_2}")
  string(REPLACE "&" ";" args "${CMAKE_MATCH_4}")
  add_test(NAME device_profile_applied_${profile}
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> -DOUT_DIR=${ENGINE_TEST_OUTPUT_DIR}
                   -DPROFILE=${PROJECT_SOURCE_DIR}/tests/data/device_profiles/${profile}.json "-DEXPECT=${expect}"
                   "-DARGS=${args}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/device_profile_applied.cmake)
  set_tests_properties(device_profile_applied_${profile} PROPERTIES LABELS "render"
                       ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 300)
endforeach()

add_test(NAME demo_device_faults_present
         COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> -DFAULTS=present:device-lost:0,present:device-lost:3
                 -DOUT_DIR=${ENGINE_TEST_OUTPUT_DIR} -DWRAPPER=${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh
                 "-DARGS=${demo_fault_args};--ui;off" -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_fault_runs.cmake)
set_tests_properties(demo_device_faults_present PROPERTIES LABELS "render;window" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 300)

# The README's headless command end to end: a PNG and a report with 0 validation errors.
add_test(NAME demo_cli_headless_screenshot_and_report
         COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> -DOUT_DIR=${ENGINE_TEST_OUTPUT_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_headless_run.cmake)
set_tests_properties(demo_cli_headless_screenshot_and_report PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# --help, a default run's output, the progress lines and the report's types.
add_test(NAME demo_cli_output
         COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> -DOUT_DIR=${ENGINE_TEST_OUTPUT_DIR}
                 "-DSCENES=demo;shadows;spotlights;reflections;mixed;transparent;manylights;decals;peer"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_cli_output.cmake)
set_tests_properties(demo_cli_output PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 600)

# The engine's render harness (tests/support), with which the engine's render tests render the
# built-in scenes, against the demo's run loop: the same pixels and frame-debugger events.
add_executable(harness_parity_tests harness_parity_test.cpp)
target_link_libraries(harness_parity_tests PRIVATE game_demo engine_render_harness engine_test_support GTest::gtest_main)
gtest_discover_tests(harness_parity_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# The editor through the demo's run loop: scripted edits (--edit) against geometry, undo and save
# giving back the same plan and bits, picking in both paths.
add_executable(demo_editor_tests demo_editor_test.cpp)
target_link_libraries(demo_editor_tests PRIVATE game_demo engine_test_support GTest::gtest_main)
target_compile_definitions(demo_editor_tests PRIVATE ENGINE_TEST_OUTPUT_DIR="${ENGINE_TEST_OUTPUT_DIR}")
gtest_discover_tests(demo_editor_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# The editor in a window (Xvfb) at 1280x720: its columns beside the view, scripted edits, the
# panel drawn into the screenshot (tests/test-output/editor-window.png, to look at).
add_test(NAME demo_editor_window
         COMMAND ${PROJECT_SOURCE_DIR}/tests/support/with_xvfb.sh $<TARGET_FILE:demo> --scene demo --frames 6
                 --size 1280x720 --ui-in-screenshot --edit ${PROJECT_SOURCE_DIR}/tests/data/editor/window_session.json
                 --screenshot ${ENGINE_TEST_OUTPUT_DIR}/editor-window.png --report ${ENGINE_TEST_OUTPUT_DIR}/editor-window.json)
set_tests_properties(demo_editor_window PROPERTIES LABELS "render;window" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}"
                     PASS_REGULAR_EXPRESSION "1280x720, 6 frames.* 0 validation errors; wrote"
                     FAIL_REGULAR_EXPRESSION "refused")
