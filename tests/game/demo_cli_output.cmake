# What the demo prints and writes, as a user sees it (-DDEMO=... -DOUT_DIR=... -DSCENES="a;b;..."):
#  - --help ends with the scene names, the feature settings, the keys, the exit codes and an example;
#  - a default run (no flags, no display) prints its one result line and nothing else, and writes demo.png;
#  - a long headless run prints "frame i of N" progress lines to stderr, at most one a second;
#  - the report's fields have the types the README gives (schemaVersion, gpuFrameMs number or null, ...).
function(demo_run)
  cmake_parse_arguments(ARG "" "DIR" "ARGS" ${ARGN})
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${DEMO} ${ARG_ARGS}
                  WORKING_DIRECTORY ${ARG_DIR} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 300)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "demo ${ARG_ARGS} exited ${code}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

set(work ${OUT_DIR}/cli_output)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})

# --help
demo_run(DIR ${work} ARGS --help)
foreach(expected "Scenes (--scene):" "Feature settings (--set NAME=VALUE" "Keys (in a window):" "F12: screenshot" "Exit codes:" "  2  bad flags" "Example:"
                 ${SCENES})
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "demo --help lacks '${expected}':\n${out}")
  endif()
endforeach()
string(STRIP "${out}" help)
string(REGEX MATCH "[^\n]*$" last_line "${help}")
if(NOT last_line MATCHES "^ *demo --scene ")
  message(FATAL_ERROR "demo --help should end with an example, ends with '${last_line}'")
endif()

# A default run: one line on stdout, nothing on stderr.
demo_run(DIR ${work} ARGS)
string(STRIP "${out}" line)
if(NOT line MATCHES "^demo: demo, [a-z]+ [HL]DR, 1280x720, 1 frames, .*0 validation errors; wrote demo.png$"
   OR line MATCHES "\n" OR NOT err STREQUAL "")
  message(FATAL_ERROR "a default run should print its result line only\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT EXISTS ${work}/demo.png)
  message(FATAL_ERROR "a default headless run wrote no demo.png")
endif()

# Progress: at most one line a second; some when the run takes a few seconds.
string(TIMESTAMP started "%s")
demo_run(DIR ${work} ARGS --headless --frames 2500 --size 32x18 --report ${work}/long.json --screenshot ${work}/long.png)
string(TIMESTAMP finished "%s")
math(EXPR seconds "${finished} - ${started}")
string(REGEX MATCHALL "demo: frame [0-9]+ of 2500, [0-9.]+ ms/frame\n" progress "${err}")
list(LENGTH progress progress_lines)
string(REGEX REPLACE "demo: frame [0-9]+ of 2500, [0-9.]+ ms/frame\n" "" other "${err}")
if(NOT other STREQUAL "")
  message(FATAL_ERROR "stderr holds more than progress lines:\n${err}")
endif()
math(EXPR most "${seconds} + 1")
if(progress_lines GREATER most)
  message(FATAL_ERROR "${progress_lines} progress lines in ${seconds} s (at most one a second):\n${err}")
endif()
if(seconds GREATER_EQUAL 4 AND progress_lines LESS 1)
  message(FATAL_ERROR "a ${seconds} s run printed no progress")
endif()

# The report's types.
file(READ ${work}/long.json report)
function(expect_type type)
  string(JSON actual TYPE "${report}" ${ARGN})
  if(NOT actual MATCHES "^(${type})$")
    message(FATAL_ERROR "report ${ARGN}: ${actual}, expected ${type}")
  endif()
endfunction()
expect_type(NUMBER schemaVersion)
string(JSON schema GET "${report}" schemaVersion)
if(NOT schema EQUAL 2)
  message(FATAL_ERROR "schemaVersion ${schema}, expected 2")
endif()
expect_type("NUMBER|NULL" timings gpuFrameMs)
foreach(field "timings;frameMsMedian" "timings;cpuFrameMs" "timings;frames" "drawCalls;total" "validationErrors"
              "stats;triangles" "stats;vertices" "stats;setPassCalls" "stats;renderTargetBytes"
              "memory;residentBytes" "memory;peakResidentBytes" "memory;deviceBytes" "memory;deviceAllocations"
              "memory;deviceUsedBytes" "memory;budget;bytes" "memory;budget;usageBytes" width height tier)
  expect_type(NUMBER ${field})
endforeach()
foreach(field scene path device view)
  expect_type(STRING ${field})
endforeach()
expect_type(BOOLEAN hdr)
expect_type(BOOLEAN memory budget fromExtension)
expect_type(ARRAY events)
expect_type(OBJECT drawCalls byPass)
expect_type(OBJECT timings byPass)
expect_type(OBJECT settings) # the declared feature settings, {} while no feature declares one
expect_type(OBJECT validationWarnings) # the layer's warnings by id, {} without any
string(JSON gbuffer_ms ERROR_VARIABLE no_gbuffer GET "${report}" timings byPass gbuffer)
string(JSON gpu_type TYPE "${report}" timings gpuFrameMs)
if(gpu_type STREQUAL "NUMBER" AND no_gbuffer)
  message(FATAL_ERROR "a deferred run with GPU timestamps has no timings.byPass.gbuffer: ${report}")
endif()
# The counters of the last frame, and memory after the run: the process's resident bytes (Linux)
# and the backend's device memory, at least the output's render targets.
foreach(field "stats;triangles" "stats;setPassCalls" "stats;renderTargetBytes" "memory;residentBytes"
              "memory;peakResidentBytes" "memory;deviceBytes" "memory;deviceAllocations")
  string(JSON value GET "${report}" ${field})
  if(value LESS 1)
    message(FATAL_ERROR "${field} is ${value}")
  endif()
endforeach()
string(JSON targets GET "${report}" stats renderTargetBytes)
# The peak is at least what is resident at the end.
string(JSON resident GET "${report}" memory residentBytes)
string(JSON peak GET "${report}" memory peakResidentBytes)
if(peak LESS resident)
  message(FATAL_ERROR "memory.peakResidentBytes ${peak} is below residentBytes ${resident}")
endif()
string(JSON device_bytes GET "${report}" memory deviceBytes)
string(JSON used_bytes GET "${report}" memory deviceUsedBytes)
if(used_bytes LESS targets OR device_bytes LESS used_bytes)
  message(FATAL_ERROR "memory.deviceUsedBytes ${used_bytes} is less than the render targets' ${targets}, "
                      "or more than the allocations' deviceBytes ${device_bytes}")
endif()
# Sub-allocated (issue 27): the demo scene's buffers and images live in at most 32 allocations.
string(JSON allocations GET "${report}" memory deviceAllocations)
if(allocations GREATER 32)
  message(FATAL_ERROR "memory.deviceAllocations ${allocations}: more than 32 for the demo scene")
endif()
message(STATUS "help, default run, ${progress_lines} progress lines in ${seconds} s, report types: ok")
