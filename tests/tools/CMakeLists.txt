# The scripts under tools/ that tests can run without a device.
find_program(ENGINE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(ENGINE_PYTHON3)
  add_test(NAME gpu_check_summary
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${ENGINE_PYTHON3} -DSCRIPT=${PROJECT_SOURCE_DIR}/tools/gpu_check_summary.py
                   -DDATA=${PROJECT_SOURCE_DIR}/tests/data/gpu_check -DALLOW_LIST=${PROJECT_SOURCE_DIR}/engine/vulkan/README.md
                   -DOUT=${ENGINE_TEST_OUTPUT_DIR}/gpu-check-summary.md -P ${CMAKE_CURRENT_SOURCE_DIR}/gpu_check_summary.cmake)
  set_tests_properties(gpu_check_summary PROPERTIES LABELS "unit")
endif()
