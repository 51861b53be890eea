lecosim_add_python_test(settling_terminal_velocity NEEDS lecosimFoam
  SCRIPT check_settling.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case ${CMAKE_CURRENT_SOURCE_DIR}/case3d
         ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration foam_solver)
