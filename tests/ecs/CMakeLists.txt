# ecs_tests: unit tests for engine/ecs, one file per header.
include(GoogleTest)

add_executable(ecs_tests
  component_storage_test.cpp
  entity_test.cpp
  registry_test.cpp
  stress_test.cpp
  view_test.cpp
)
target_link_libraries(ecs_tests PRIVATE engine_ecs GTest::gtest_main)
gtest_discover_tests(ecs_tests DISCOVERY_MODE PRE_TEST)
