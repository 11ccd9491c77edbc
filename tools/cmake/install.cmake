# `cmake --install build --prefix P`: the engine's libraries and headers, a CMake package for
# find_package(deferred_engine CONFIG), the demo and gltf-info, the SPIR-V shaders (and their GLSL,
# for hot reload) and the built-in assets. Binaries find their data through
# engine/core/data_paths.hpp: <P>/share/deferred_engine, walking up from <P>/bin.
include(CMakePackageConfigHelpers)

set(ENGINE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/deferred_engine)
set(ENGINE_INSTALL_DATADIR ${CMAKE_INSTALL_DATAROOTDIR}/deferred_engine)

# The static libraries, with the helpers they link privately (a static library's private links
# are still its users' link lines, so they must be in the package too).
install(TARGETS engine_core engine_geometry engine_ecs engine_scene engine_assets engine_render engine_platform engine_vulkan
                engine_shader_compiler engine_imgui_backends imgui_lib
        EXPORT deferred_engine_targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The glTF reader's internal header (engine/assets/gltf/) is no part of the interface: not installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/engine
        FILES_MATCHING PATTERN "*.hpp" PATTERN "gltf" EXCLUDE)
install(EXPORT deferred_engine_targets NAMESPACE deferred_engine:: DESTINATION ${ENGINE_INSTALL_CMAKEDIR}
        FILE deferred_engine-targets.cmake)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/deferred_engine-config.cmake.in
                              ${CMAKE_BINARY_DIR}/deferred_engine-config.cmake
                              INSTALL_DESTINATION ${ENGINE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/deferred_engine-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/deferred_engine-config.cmake ${CMAKE_BINARY_DIR}/deferred_engine-config-version.cmake
        DESTINATION ${ENGINE_INSTALL_CMAKEDIR})

# Run-time data, in the layout data_paths.hpp reads.
install(DIRECTORY ${ENGINE_SHADER_OUTPUT_DIR}/ DESTINATION ${ENGINE_INSTALL_DATADIR}/shaders
        FILES_MATCHING PATTERN "*.spv")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${ENGINE_INSTALL_DATADIR}/glsl
        FILES_MATCHING PATTERN "*.vert" PATTERN "*.frag" PATTERN "*.comp" PATTERN "*.glsl")
# The header the build generated from shaders/specialization_constants.txt: beside the GLSL for hot
# reload (default_shader_include_dir()), and beside engine/vulkan/spec_constants.hpp, which includes it.
install(FILES ${ENGINE_SPEC_CONSTANTS_HEADER} DESTINATION ${ENGINE_INSTALL_DATADIR}/glsl_generated)
install(FILES ${ENGINE_SPEC_CONSTANTS_HEADER} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/engine/vulkan)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenes ${PROJECT_SOURCE_DIR}/assets/models
        DESTINATION ${ENGINE_INSTALL_DATADIR}/assets)
install(FILES ${PROJECT_SOURCE_DIR}/assets/README.md ${PROJECT_SOURCE_DIR}/LICENSE
        DESTINATION ${ENGINE_INSTALL_DATADIR})

if(TARGET demo)
  install(TARGETS demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
if(TARGET gltf_info)
  install(TARGETS gltf_info RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
