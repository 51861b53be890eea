if(TARGET lecosimFoam)
  add_test(NAME settling_terminal_velocity
    COMMAND ${LECOSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_settling.py
            $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(settling_terminal_velocity PROPERTIES LABELS "integration;foam_solver" TIMEOUT 600)
endif()
