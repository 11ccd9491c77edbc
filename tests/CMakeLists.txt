# Unit tests mirror engine/; render tests run headless on lavapipe with validation on.
# ENGINE_BUILD_DEVICE_TESTS off (the `fuzz` preset) builds only the tests that need neither a device
# nor a window: the CPU tests, which that preset runs under the sanitizers.
# Every gtest executable registers its tests with ctest (gtest_discover_tests, PRE_TEST discovery so
# building does not need to run the binaries).
set(ENGINE_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)
# Every render test (label "render") runs with the validation layer's synchronization validation
# on as well: a hazard is a validation error, and any validation error fails the test.
set(ENGINE_RENDER_TEST_ENVIRONMENT "VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT")
file(MAKE_DIRECTORY ${ENGINE_TEST_OUTPUT_DIR})

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(ecs)
add_subdirectory(scene)
add_subdirectory(assets)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(vulkan)
add_subdirectory(game)
add_subdirectory(fuzz)
add_subdirectory(tools)
if(ENGINE_BUILD_DEVICE_TESTS)
  add_subdirectory(install)
endif()
if(ENGINE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
