add_executable(vulkan_tests backend_tests.cpp)
target_link_libraries(vulkan_tests PRIVATE engine_vulkan engine_test_support GTest::gtest_main engine_warnings)
gtest_discover_tests(vulkan_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render")
