if(TARGET lecosimFoam)
  add_test(NAME foam_channel_poiseuille
    COMMAND ${LECOSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_channel.py
            $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(foam_channel_poiseuille PROPERTIES LABELS "integration;foam_solver" TIMEOUT 600)
endif()
