# scene_tests: unit tests for engine/scene (components, world transforms, bounds, camera matrices,
# decal checks).
include(GoogleTest)

add_executable(scene_tests
  bounds_test.cpp
  camera_test.cpp
  decal_test.cpp
  light_and_probe_test.cpp
  material_test.cpp
  transform_system_test.cpp
  transform_test.cpp
)
target_link_libraries(scene_tests PRIVATE engine_scene GTest::gtest_main)
gtest_discover_tests(scene_tests DISCOVERY_MODE PRE_TEST)
