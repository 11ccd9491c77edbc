# Fuzz targets (fuzz_targets.hpp): one library of the targets' functions, replayed over the committed
# corpus by fuzz_regression_tests in every build, and one libFuzzer executable per target when
# ENGINE_BUILD_FUZZERS is on (the `fuzz` preset: clang, ASan + UBSan; tools/dev fuzz runs them).
add_library(engine_fuzz_targets STATIC fuzz_targets.cpp)
target_include_directories(engine_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(engine_fuzz_targets PRIVATE ENGINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(engine_fuzz_targets PUBLIC game_demo engine_shader_compiler engine_assets engine_render)

add_executable(fuzz_regression_tests fuzz_regression_test.cpp)
target_compile_definitions(fuzz_regression_tests PRIVATE ENGINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_regression_tests PRIVATE engine_fuzz_targets GTest::gtest_main)
gtest_discover_tests(fuzz_regression_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)

if(ENGINE_BUILD_FUZZERS)
  foreach(target gltf_loader scene_instantiate image_decode demo_arguments shader_compile)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE ENGINE_FUZZ_TARGET=${target})
    target_link_libraries(fuzz_${target} PRIVATE engine_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    list(APPEND fuzz_executables fuzz_${target})
  endforeach()
  add_custom_target(fuzzers DEPENDS ${fuzz_executables})
endif()
