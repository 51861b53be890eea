if(TARGET lecosimFoam)
  add_test(NAME packed_bed_pressure_drop
    COMMAND ${LECOSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_packed_bed.py
            $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(packed_bed_pressure_drop PROPERTIES LABELS "integration;foam_solver" TIMEOUT 900)
endif()
