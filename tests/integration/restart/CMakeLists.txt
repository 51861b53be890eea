if(TARGET lecosimFoam)
  add_test(NAME restart_continue_run
    COMMAND ${LECOSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py
            ${PROJECT_SOURCE_DIR}/cases/wachem2001/run ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(restart_continue_run PROPERTIES
    LABELS "integration;foam_solver;cases" TIMEOUT 600
    ENVIRONMENT "LECOSIM_BUILD=${CMAKE_BINARY_DIR}")
endif()
