# Frontend tests run without a device; demo render tests go through the demo's own code headless.
add_executable(render_frontend_tests
  frame_planner_test.cpp
  plan_semantics_test.cpp
  frame_debugger_test.cpp
  culling_test.cpp
  light_volumes_test.cpp
  reflection_probes_test.cpp
  sky_ambient_test.cpp
  sort_key_test.cpp
  batching_test.cpp
  quality_tiers_test.cpp
  forward_lights_test.cpp
  extract_test.cpp
  depth_views_test.cpp
  shadow_cascades_test.cpp
  shadow_views_test.cpp
  shadow_plan_test.cpp)
target_link_libraries(render_frontend_tests PRIVATE engine_render GTest::gtest_main)
gtest_discover_tests(render_frontend_tests DISCOVERY_MODE PRE_TEST)

# validate_plan (frontend only, no device): every plan of the built-in scenes passes, each bad
# index is refused by name.
add_executable(validate_plan_tests validate_plan_test.cpp)
target_link_libraries(validate_plan_tests PRIVATE engine_test_scenes engine_render GTest::gtest_main)
gtest_discover_tests(validate_plan_tests DISCOVERY_MODE PRE_TEST)

# The seed's scenes against the tutorial's draw-call table (frontend only, no device).
add_executable(seed_scene_tests seed_scene_test.cpp)
target_link_libraries(seed_scene_tests PRIVATE engine_test_scenes engine_render GTest::gtest_main)
gtest_discover_tests(seed_scene_tests DISCOVERY_MODE PRE_TEST)

if(NOT ENGINE_BUILD_DEVICE_TESTS)
  return()
endif()

# The demo scene's forward goldens, batching and MSAA against the plain image, cached shadow maps and
# probe captures over frames.
add_executable(demo_render_tests demo_render_test.cpp)
target_link_libraries(demo_render_tests PRIVATE engine_render_harness engine_test_support GTest::gtest_main)
gtest_discover_tests(demo_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# The deferred path against the forward path, its light-volume stencil, debug views and goldens.
add_executable(deferred_render_tests deferred_render_test.cpp)
target_link_libraries(deferred_render_tests
  PRIVATE engine_render_harness engine_vulkan engine_scene engine_test_support GTest::gtest_main)
gtest_discover_tests(deferred_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Shadows as geometry: where a caster's shadow must land, for each light kind, in both paths.
add_executable(shadow_render_tests shadow_render_test.cpp)
target_link_libraries(shadow_render_tests
  PRIVATE engine_render engine_vulkan engine_scene engine_test_support GTest::gtest_main)
gtest_discover_tests(shadow_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Reflection probes as geometry: a box-projected mirror room, and the prefilter's mean.
add_executable(probe_render_tests probe_render_test.cpp)
target_link_libraries(probe_render_tests
  PRIVATE engine_render engine_vulkan engine_scene engine_test_support GTest::gtest_main)
gtest_discover_tests(probe_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Hostile scenes (100,000 lights, no objects, overflowing, zero-scale and mirrored transforms,
# degenerate cameras, a million triangles, a 16384-square texture, a 10,000-deep node chain): a
# clean image or a clear error, never a crash or a hang.
add_executable(hostile_scene_tests hostile_scene_test.cpp)
target_link_libraries(hostile_scene_tests PRIVATE engine_render_harness engine_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(hostile_scene_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 600)

# The demo binary itself: a bad flag is a clear message and exit code 2, never a crash.
foreach(bad_flags "--size;banana" "--size;65536x65536" "--path;sideways" "--tier;7" "--frames;0" "--scene;no-such-scene;--headless" "--no-such-flag"
                  "--ui;maybe" "--headless;--script;Z@3" "--headless;--script;F12@0;--screenshot-dir;/nonexistent/shots")
  string(REPLACE ";" "_" test_suffix "${bad_flags}")
  string(REGEX REPLACE "[^A-Za-z0-9_]" "" test_suffix "${test_suffix}")
  add_test(NAME demo_cli_rejects${test_suffix}
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> "-DARGS=${bad_flags}" -DEXPECTED_EXIT=2
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endforeach()

# Device faults (engine/vulkan/testing.hpp) in the demo's own process: every fifth allocation up to
# the first frame's targets (the 50s are the frame-size ones), submits and fence waits of uploads
# and of frames, a present in a window. Each must be exit code 3 with the VkResult named, no
# validation error, nothing written.
set(demo_fault_args --frames 8 --size 160x90 --scene demo)
foreach(set_of_faults
    "allocations=allocation:out-of-device-memory:0,allocation:out-of-device-memory:5,allocation:out-of-device-memory:10,allocation:out-of-device-memory:15,allocation:out-of-device-memory:20,allocation:out-of-device-memory:25,allocation:out-of-device-memory:30,allocation:out-of-device-memory:35,allocation:out-of-device-memory:40,allocation:out-of-device-memory:45,allocation:out-of-device-memory:50,allocation:out-of-device-memory:55"
    "submits=submit:device-lost:0,submit:device-lost:6,submit:device-lost:12,submit:device-lost:16,submit:device-lost:19,submit:out-of-device-memory:17"
    "fence_waits=fence-wait:device-lost:0,fence-wait:device-lost:8,fence-wait:device-lost:14,fence-wait:device-lost:18")
  string(REGEX REPLACE "=.*" "" name "${set_of_faults}")
  string(REGEX REPLACE ".*=" "" faults "${set_of_faults}")
  add_test(NAME demo_device_faults_${name}
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo> -DFAULTS=${faults} -DOUT_DIR=${ENGINE_TEST_OUTPUT_DIR}
                   "-DARGS=--headless;${demo_fault_args}" -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_fault_runs.cmake)
  set_tests_properties(demo_device_faults_${name} PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 600)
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
                 "-DSCENES=demo;shadows;spotlights;reflections;mixed;transparent;manylights;peer"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_cli_output.cmake)
set_tests_properties(demo_cli_output PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 600)

# The shared models rendered as the demo renders a scene file; Draco files against their originals.
add_executable(model_render_tests model_render_test.cpp)
target_link_libraries(model_render_tests PRIVATE engine_render_harness engine_test_support GTest::gtest_main)
gtest_discover_tests(model_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")
