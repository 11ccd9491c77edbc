# assets_tests: meshes, images and the glTF loader (hand-made files, the Khronos validator corpus and
# the models in tests/data/models). gltf_corpus_asan runs the glTF tests again under AddressSanitizer and
# UndefinedBehaviorSanitizer.
set(gltf_test_sources
  gltf_bad_input_test.cpp
  gltf_corpus_test.cpp
  gltf_loader_test.cpp
  gltf_models_test.cpp)

# The glTF tests are compiled once, into an object library both executables link: only the loader
# itself is built a second time, instrumented.
add_library(gltf_test_objects OBJECT ${gltf_test_sources})
target_include_directories(gltf_test_objects PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(gltf_test_objects PRIVATE engine_core engine_scene glm::glm nlohmann_json::nlohmann_json
                                                GTest::gtest)

add_executable(assets_tests image_io_test.cpp mipmaps_test.cpp $<TARGET_OBJECTS:gltf_test_objects>)
target_link_libraries(assets_tests PRIVATE engine_assets engine_test_support GTest::gtest_main)
gtest_discover_tests(assets_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

# The loader's own sources, compiled once more with the sanitizers into a library of their own (the
# Debian draco library it links is not instrumented; its calls are checked from our side only).
# Any report aborts the run (-fno-sanitize-recover), so the test passes only with none.
find_package(draco CONFIG REQUIRED)
set(asan_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(geometry_dir ${PROJECT_SOURCE_DIR}/engine/geometry)
add_library(gltf_loader_asan STATIC
  ${ENGINE_GLTF_SOURCES}
  ${geometry_dir}/mesh_data.cpp
  ${geometry_dir}/tangents.cpp)
target_compile_options(gltf_loader_asan PRIVATE ${asan_flags} -O1)
target_link_options(gltf_loader_asan PUBLIC ${asan_flags})
target_include_directories(gltf_loader_asan SYSTEM PRIVATE ${ENGINE_TINYGLTF_INCLUDE_DIR})
target_link_libraries(gltf_loader_asan PUBLIC engine_core engine_scene glm::glm
                                        PRIVATE draco::draco nlohmann_json::nlohmann_json)

add_executable(gltf_corpus_asan $<TARGET_OBJECTS:gltf_test_objects> ${PROJECT_SOURCE_DIR}/tests/support/golden_image.cpp)
target_compile_options(gltf_corpus_asan PRIVATE ${asan_flags})
target_include_directories(gltf_corpus_asan PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(gltf_corpus_asan PRIVATE
  ENGINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ENGINE_TEST_OUTPUT_DIR="${ENGINE_TEST_OUTPUT_DIR}/asan")
target_link_libraries(gltf_corpus_asan PRIVATE gltf_loader_asan nlohmann_json::nlohmann_json GTest::gtest_main
                                              )
file(MAKE_DIRECTORY ${ENGINE_TEST_OUTPUT_DIR}/asan)
add_test(NAME gltf_corpus_asan COMMAND gltf_corpus_asan)
set_tests_properties(gltf_corpus_asan PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
