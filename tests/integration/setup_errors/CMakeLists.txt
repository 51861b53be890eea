add_test(NAME setup_bad_environment
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_setup_errors.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(setup_bad_environment PROPERTIES LABELS "integration;bad-input;setup" TIMEOUT 300)
