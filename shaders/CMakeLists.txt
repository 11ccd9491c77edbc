# GLSL -> SPIR-V at build time, one custom command per shader, into the build folder only.
# --depfile makes a change to an included file (lighting.glsl) rebuild every shader that includes it.
# A shader that fails to compile fails the build with glslang's own message.
# Into the build tree's data folder (engine/core/data_paths.hpp), where the backend looks for them.
set(ENGINE_SHADER_OUTPUT_DIR ${ENGINE_DATA_BUILD_DIR}/shaders CACHE INTERNAL "Where compiled SPIR-V lives")
file(MAKE_DIRECTORY ${ENGINE_SHADER_OUTPUT_DIR})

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
            -I${CMAKE_CURRENT_SOURCE_DIR}
            --depfile ${output}.d
            -o ${output} ${source}
    DEPENDS ${source}
    DEPFILE ${output}.d
    COMMENT "glslang ${name}"
    VERBATIM)
  list(APPEND spirv_outputs ${output})
endforeach()

add_custom_target(engine_shaders ALL DEPENDS ${spirv_outputs})
