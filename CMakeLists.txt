cmake_minimum_required(VERSION 3.25)
project(deferred_engine LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(ENGINE_BUILD_TESTS "Build the test suite" ON)
option(ENGINE_BUILD_BENCHMARKS "Build the benchmarks" ON)

# Every dependency is a Debian package (tools/dev installs them); nothing is downloaded.
find_package(glm REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glfw3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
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

add_library(engine_warnings INTERFACE)
target_compile_options(engine_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/tools/cmake)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(game)
add_subdirectory(tools)

if(ENGINE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
