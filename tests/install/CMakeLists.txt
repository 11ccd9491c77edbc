# The install tree: a consumer project builds against it and renders, the installed demo runs from
# a prefix outside the build tree (tests/install/install_and_consume.cmake says what is checked).
add_test(NAME install_consumer_and_demo
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=/tmp/deferred_engine_install_test_${PROJECT_VERSION}
                 -DGENERATOR=${CMAKE_GENERATOR} -DEXPECTED_VERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install_consumer_and_demo PROPERTIES LABELS "render;install" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 600)
