# tools/gpu-check's summary of a made-up check (tests/data/gpu_check): a failed golden with its
# reason, a best-practices id outside the allow-list marked so, and the plain-validation run's
# report (not a best-practices run) left out of the counts.
cmake_minimum_required(VERSION 3.20)
file(REMOVE ${OUT})
execute_process(COMMAND ${PYTHON} ${SCRIPT} --device ${DATA}/device.json --junit ${DATA}/tests.xml
                        --reports ${DATA}/reports --allow-list ${ALLOW_LIST} --out ${OUT}
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "gpu_check_summary.py failed (${code}): ${err}")
endif()
file(READ ${OUT} summary)
foreach(expected
        "- device: Example GPU (discrete)"
        "- device-local budget: 8192 MiB (VK_EXT_memory_budget)"
        "## Render tests: 1 passed, 1 failed"
        "- FAILED `EveryScene/SceneGolden.MatchesGolden/shadows_deferred_ldr`: golden_test.cpp:40: Failure Expected: within tolerance, 3.1% of the pixels differ"
        "## Best practices: 9 warnings in 1 runs"
        "| `UNASSIGNED-BestPractices-Pipeline-SortAndBind` | 7 | yes |"
        "| `UNASSIGNED-BestPractices-Example-NotAllowed` | 2 | **no** |"
        "Outside the allow-list (engine/vulkan/README.md): `UNASSIGNED-BestPractices-Example-NotAllowed` x2")
  string(FIND "${summary}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the summary lacks '${expected}':\n${summary}")
  endif()
endforeach()
