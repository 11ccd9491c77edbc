# The vendors' best practices as a test (issue 27): runs ${DEMO} on ${SCENE} forward, deferred,
# deferred tiled and deferred at tier 3 (Unity's layout, screen-space shadows), 3 frames at 160x90,
# with the validation layer's best practices and every vendor's checks on, and fails on any
# warning whose id is not in the allow-list of ${ALLOW_LIST} (engine/vulkan/README.md, between its
# "best-practices allow-list" markers, one "- `ID`: why it stays" a line). Then the same runs with
# plain validation (synchronization validation, as every render test) must give no warning at all.
cmake_minimum_required(VERSION 3.20) # IN_LIST
file(STRINGS ${ALLOW_LIST} readme)
set(allowed "")
set(in_list OFF)
foreach(line IN LISTS readme)
  if(line MATCHES "best-practices allow-list begin")
    set(in_list ON)
  elseif(line MATCHES "best-practices allow-list end")
    set(in_list OFF)
  elseif(in_list AND line MATCHES "^- `([A-Za-z0-9_-]+)`: .+")
    list(APPEND allowed ${CMAKE_MATCH_1})
  endif()
endforeach()
if(NOT allowed)
  message(FATAL_ERROR "no allow-list found in ${ALLOW_LIST}")
endif()

set(best_practices
    "VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT:VALIDATION_CHECK_ENABLE_VENDOR_SPECIFIC_ALL")
set(plain "VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT")
set(failures "")
foreach(mode best_practices plain)
  foreach(variant "forward" "deferred" "deferred;--lighting;tiled" "deferred;--tier;3")
    string(REPLACE ";" "_" name "${SCENE}_${mode}_${variant}")
    string(REGEX REPLACE "[^A-Za-z0-9_]" "" name "${name}")
    set(report ${OUT_DIR}/best-practices-${name}.json)
    file(REMOVE ${report})
    set(ENV{VK_LAYER_ENABLES} ${${mode}})
    execute_process(COMMAND ${DEMO} --scene ${SCENE} --path ${variant} --headless --validation on --frames 3
                            --size 160x90 --screenshot ${OUT_DIR}/best-practices-${name}.png --report ${report}
                    RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 300)
    if(NOT code EQUAL 0)
      message(FATAL_ERROR "${name}: exit code ${code}\n${out}\n${err}")
    endif()
    file(READ ${report} json)
    string(JSON count LENGTH "${json}" validationWarnings)
    if(count EQUAL 0)
      continue()
    endif()
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      string(JSON id MEMBER "${json}" validationWarnings ${i})
      string(JSON times GET "${json}" validationWarnings ${id})
      if(mode STREQUAL "best_practices" AND id IN_LIST allowed)
        continue()
      endif()
      # The layer's first message of that id, for the failure's text.
      string(REGEX MATCH "\\[ ${id} \\][^\n]*" example "${err}")
      string(APPEND failures "\n${name}: ${id} x${times}: ${example}")
    endforeach()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "warnings outside the allow-list (${ALLOW_LIST}):${failures}")
endif()
message(STATUS "${SCENE}: no warning outside the allow-list (${allowed})")
