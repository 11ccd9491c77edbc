# assets_tests: meshes, images and the glTF loader (hand-made files, the Khronos validator corpus and
# the models in tests/data/models). The sanitizer build (the `fuzz` preset, tools/dev test) runs
# them again under AddressSanitizer and UndefinedBehaviorSanitizer with the other CPU tests.
add_executable(assets_tests
  image_io_test.cpp
  mipmaps_test.cpp
  texture_compression_test.cpp
  gltf_bad_input_test.cpp
  gltf_corpus_test.cpp
  gltf_decal_test.cpp
  gltf_loader_test.cpp
  gltf_models_test.cpp)
target_link_libraries(assets_tests PRIVATE engine_assets engine_test_support nlohmann_json::nlohmann_json
                                           GTest::gtest_main)
gtest_discover_tests(assets_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)
