# Runs ${DEMO} once per fault in ${FAULTS} (comma-separated, each POINT:FAULT:CALLS_FIRST, see
# engine/vulkan/testing.hpp) with ENGINE_INJECT_FAULT set, and checks that every run
#   - exits with code 3 and says on stderr that the device failed, naming the VkResult,
#   - reports no validation error (the object tracker names anything not destroyed at teardown),
#   - leaves no screenshot, no report and no temporary file behind.
# ${WRAPPER} (optional) runs the demo, e.g. under Xvfb for the present faults.
string(REPLACE "," ";" FAULTS "${FAULTS}")
foreach(fault IN LISTS FAULTS)
  set(dir ${OUT_DIR}/fault-${fault})
  string(REPLACE ":" "_" dir "${dir}")
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  set(ENV{ENGINE_INJECT_FAULT} ${fault})
  execute_process(COMMAND ${WRAPPER} ${DEMO} ${ARGS} --screenshot ${dir}/shot.png --report ${dir}/report.json
                  WORKING_DIRECTORY ${dir} RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 120)
  string(REGEX MATCH "out-of-device-memory" oom "${fault}")
  set(result VK_ERROR_DEVICE_LOST)
  if(oom)
    set(result VK_ERROR_OUT_OF_DEVICE_MEMORY)
  endif()
  if(NOT code EQUAL 3)
    message(FATAL_ERROR "${fault}: exit code ${code}, expected 3\nstdout: ${out}\nstderr: ${err}")
  endif()
  if(NOT err MATCHES "the Vulkan device failed" OR NOT err MATCHES "${result}")
    message(FATAL_ERROR "${fault}: stderr does not say the device failed with ${result}:\n${err}")
  endif()
  if("${out}${err}" MATCHES "VUID|Validation Error")
    message(FATAL_ERROR "${fault}: validation errors after the fault (a leak at teardown?):\n${err}")
  endif()
  file(GLOB left ${dir}/*)
  if(left)
    message(FATAL_ERROR "${fault}: files left behind: ${left}")
  endif()
  string(STRIP "${err}" err)
  message(STATUS "${fault} -> 3: ${err}")
endforeach()
