# GLSL -> SPIR-V at build time, one custom command per shader, into the build folder only.
# --depfile makes a change to an included file (lighting.glsl) rebuild every shader that includes it.
# A shader that fails to compile fails the build with glslang's own message.
# Into the build tree's data folder (engine/core/data_paths.hpp), where the backend looks for them.
set(ENGINE_SHADER_OUTPUT_DIR ${ENGINE_DATA_BUILD_DIR}/shaders CACHE INTERNAL "Where compiled SPIR-V lives")
file(MAKE_DIRECTORY ${ENGINE_SHADER_OUTPUT_DIR})

# The headers the build generates for the shaders, the second -I folder (the data folder's
# glsl_generated, so hot reload finds it as the build did, installed too): specialization_constants.h,
# the ids of specialization_constants.txt's names, which engine/vulkan includes as well. Every shader
# depends on it (its first build needs it before the depfile knows). It is rewritten only when its
# text changes: a changed name or comment rebuilds the shaders and engine/vulkan, a changed
# comment line of the list (not copied into it) nothing.
set(ENGINE_SHADER_INCLUDE_DIR ${ENGINE_DATA_BUILD_DIR}/glsl_generated CACHE INTERNAL "Where generated GLSL headers live")
set(ENGINE_SPEC_CONSTANTS_HEADER ${ENGINE_SHADER_INCLUDE_DIR}/specialization_constants.h CACHE INTERNAL "")
file(MAKE_DIRECTORY ${ENGINE_SHADER_INCLUDE_DIR})
add_custom_command(
  OUTPUT ${ENGINE_SPEC_CONSTANTS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DLIST=${CMAKE_CURRENT_SOURCE_DIR}/specialization_constants.txt
          -DOUTPUT=${ENGINE_SPEC_CONSTANTS_HEADER} -P ${PROJECT_SOURCE_DIR}/tools/cmake/specialization_constants.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/specialization_constants.txt
          ${PROJECT_SOURCE_DIR}/tools/cmake/specialization_constants.cmake
  COMMENT "specialization_constants.h"
  VERBATIM)

file(GLOB ENGINE_SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)

set(spirv_outputs "")
foreach(source ${ENGINE_SHADER_SOURCES})
  get_filename_component(name ${source} NAME)
  set(output ${ENGINE_SHADER_OUTPUT_DIR}/${name}.spv)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 --quiet
            -I${CMAKE_CURRENT_SOURCE_DIR} -I${ENGINE_SHADER_INCLUDE_DIR}
            --depfile ${output}.d
            -o ${output} ${source}
    DEPENDS ${source} ${ENGINE_SPEC_CONSTANTS_HEADER}
    DEPFILE ${output}.d
    COMMENT "glslang ${name}"
    VERBATIM)
  list(APPEND spirv_outputs ${output})
endforeach()

add_custom_target(engine_shaders ALL DEPENDS ${spirv_outputs} ${ENGINE_SPEC_CONSTANTS_HEADER})
