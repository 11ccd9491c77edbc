# Shared test helpers: golden-image comparison and the paths tests read and write.
add_library(engine_test_support golden_image.cpp)
target_include_directories(engine_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine_test_support PUBLIC engine_assets GTest::gtest)
target_compile_definitions(engine_test_support PUBLIC
  ENGINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ENGINE_TEST_OUTPUT_DIR="${ENGINE_TEST_OUTPUT_DIR}")
