cmake_minimum_required(VERSION 3.25)
project(deferred_engine VERSION 0.4.0 DESCRIPTION "Unity's built-in deferred and forward shading paths on Vulkan"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# The engine libraries always build; everything else only when this is the top-level project (or
# when asked for), so another project can add_subdirectory() the engine and get just the engine.
option(ENGINE_BUILD_GAME "Build the demo (game/)" ${PROJECT_IS_TOP_LEVEL})
option(ENGINE_BUILD_TOOLS "Build gltf-info and make-scenes (tools/)" ${PROJECT_IS_TOP_LEVEL})
option(ENGINE_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(ENGINE_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(ENGINE_WARNINGS_AS_ERRORS "Fail the build on a compiler warning (CI turns it on)" OFF)
option(ENGINE_BUILD_DEVICE_TESTS "Build the tests that need a Vulkan device or a window (off: the CPU tests only)" ON)
option(ENGINE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ENGINE_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
option(ENGINE_INSTALL "Generate the install rules and the deferred_engine package" ${PROJECT_IS_TOP_LEVEL})
if(ENGINE_BUILD_TESTS AND NOT ENGINE_BUILD_GAME)
  message(FATAL_ERROR "ENGINE_BUILD_TESTS needs ENGINE_BUILD_GAME (the render tests drive the demo's code)")
endif()

include(GNUInstallDirs)

# Every dependency is a Debian package (tools/dev installs them); nothing is downloaded.
find_package(glm REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glfw3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED) # the demo's and the tools' command lines
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
# Dear ImGui from Debian's libimgui-dev: the library, and its GLFW + Vulkan backends compiled from
# the sources the package ships as examples (engine/vulkan builds them).
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)
find_library(STB_LIBRARY stb REQUIRED) # Debian's imgui uses libstb-dev's stb_truetype and stb_rect_pack
set(IMGUI_BACKEND_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH "imgui_impl_*.cpp from libimgui-dev")
add_library(imgui_lib INTERFACE)
target_include_directories(imgui_lib SYSTEM INTERFACE ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(imgui_lib INTERFACE ${IMGUI_LIBRARY} ${STB_LIBRARY})
set_target_properties(imgui_lib PROPERTIES EXPORT_NAME imgui)

# Warnings for every target of this project (not a parent project's). Paths in binaries are
# relative to the source and build folders (__FILE__ in asserts, debug info): no absolute source or
# build path is compiled into anything that gets installed.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers
                    -ffile-prefix-map=${PROJECT_SOURCE_DIR}/= -ffile-prefix-map=${CMAKE_BINARY_DIR}/=)
if(ENGINE_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
# Sanitizers on every target of the project (Debian's libraries stay uninstrumented: their calls
# are checked from our side). Any report aborts the process, so a test passes only with none.
if(ENGINE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ENGINE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT ENGINE_SANITIZE OR NOT ENGINE_BUILD_TESTS)
    message(FATAL_ERROR "ENGINE_BUILD_FUZZERS needs clang, ENGINE_SANITIZE and ENGINE_BUILD_TESTS (the `fuzz` preset)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link) # coverage for libFuzzer; the targets link -fsanitize=fuzzer
endif()

# The run-time data folder (engine/core/data_paths.hpp): the build tree holds the same
# share/deferred_engine/ layout as an install, so the binaries find their files the same way in both.
set(ENGINE_DATA_BUILD_DIR ${CMAKE_BINARY_DIR}/share/deferred_engine)
file(MAKE_DIRECTORY ${ENGINE_DATA_BUILD_DIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${ENGINE_DATA_BUILD_DIR}/assets SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/shaders ${ENGINE_DATA_BUILD_DIR}/glsl SYMBOLIC)

add_subdirectory(shaders)
add_subdirectory(engine)
if(ENGINE_BUILD_GAME)
  add_subdirectory(game)
endif()
if(ENGINE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(ENGINE_INSTALL)
  include(tools/cmake/install.cmake)
endif()

if(ENGINE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
