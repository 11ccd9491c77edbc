# The install tree as another project and a user see it, in a prefix outside the build tree:
#  1. cmake --install the build into PREFIX;
#  2. no installed binary or library holds the absolute source or build folder;
#  3. tests/install/consumer configures with find_package(deferred_engine), builds, and renders a
#     frame headless (its image must not be blank; ENGINE_DATA_DIR points it at the prefix's data);
#  4. PREFIX/bin/demo, run from another folder with no data variables set, renders headless and
#     answers --version.
# Inputs: -DBUILD_DIR -DSOURCE_DIR -DWORK_DIR (a scratch folder outside the build tree)
# -DGENERATOR -DEXPECTED_VERSION.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "failed (${code}): ${command}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
endfunction()

string(RANDOM LENGTH 8 suffix)
set(WORK_DIR ${WORK_DIR}-${suffix})
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

foreach(path bin/demo bin/gltf-info include/engine/core/data_paths.hpp include/engine/vulkan/backend.hpp
             include/engine/vulkan/specialization_constants.h
             share/deferred_engine/shaders/forward_base.frag.spv share/deferred_engine/glsl/lighting.glsl
             share/deferred_engine/glsl_generated/specialization_constants.h
             share/deferred_engine/assets/scenes/demo.gltf share/deferred_engine/assets/models/armor/armor.gltf
             lib/cmake/deferred_engine/deferred_engine-config.cmake)
  if(NOT EXISTS ${prefix}/${path})
    message(FATAL_ERROR "the install has no ${path}")
  endif()
endforeach()

file(GLOB installed_binaries ${prefix}/bin/* ${prefix}/lib/*.a)
foreach(binary ${installed_binaries})
  foreach(folder ${SOURCE_DIR} ${BUILD_DIR})
    execute_process(COMMAND grep -c -F ${folder} ${binary} OUTPUT_VARIABLE hits OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(hits GREATER 0)
      message(FATAL_ERROR "${binary} holds the absolute path ${folder} (${hits} times)")
    endif()
  endforeach()
endforeach()

set(consumer_build ${WORK_DIR}/consumer-build)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${consumer_build} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${consumer_build})
run(${CMAKE_COMMAND} -E env ENGINE_DATA_DIR=${prefix}/share/deferred_engine --unset=ENGINE_SHADER_DIR
    ${consumer_build}/consumer ${WORK_DIR}/consumer.png)
message(STATUS "${run_out}")

# The installed demo finds its data relative to itself, whatever the working folder.
file(MAKE_DIRECTORY ${WORK_DIR}/elsewhere)
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=ENGINE_DATA_DIR --unset=ENGINE_SHADER_DIR
                        ${prefix}/bin/demo --headless --frames 1 --size 160x90 --screenshot shot.png --report shot.json
                WORKING_DIRECTORY ${WORK_DIR}/elsewhere RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT EXISTS ${WORK_DIR}/elsewhere/shot.png)
  message(FATAL_ERROR "the installed demo failed (${code})\nstdout: ${out}\nstderr: ${err}")
endif()
file(READ ${WORK_DIR}/elsewhere/shot.json report)
string(JSON visible GET "${report}" stats visibleObjects)
if(visible LESS 1)
  message(FATAL_ERROR "the installed demo drew nothing: ${report}")
endif()
run(${prefix}/bin/demo --version)
if(NOT run_out MATCHES "deferred_engine\\) ${EXPECTED_VERSION}")
  message(FATAL_ERROR "demo --version printed '${run_out}', expected version ${EXPECTED_VERSION}")
endif()
message(STATUS "installed demo: ${out}")
file(REMOVE_RECURSE ${WORK_DIR})
