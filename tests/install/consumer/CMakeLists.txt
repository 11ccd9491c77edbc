# A project that uses the installed engine as any other project would: find_package and the
# namespaced targets, nothing from the engine's source or build tree.
cmake_minimum_required(VERSION 3.25)
project(deferred_engine_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(deferred_engine 0.4 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE deferred_engine::core deferred_engine::ecs deferred_engine::scene
                                       deferred_engine::assets deferred_engine::render deferred_engine::vulkan)
