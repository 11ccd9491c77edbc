# geometry_tests: engine/geometry's meshes, primitives and tangents, linked against nothing but it.
add_executable(geometry_tests primitives_test.cpp tangents_test.cpp)
target_link_libraries(geometry_tests PRIVATE engine_geometry GTest::gtest_main)
gtest_discover_tests(geometry_tests DISCOVERY_MODE PRE_TEST)
