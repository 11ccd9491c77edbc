# core_tests: unit tests for engine/core (errors, asserts, logging, handles).
include(GoogleTest)

add_executable(core_tests core_test.cpp)
target_link_libraries(core_tests PRIVATE engine_core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_MODE PRE_TEST)
