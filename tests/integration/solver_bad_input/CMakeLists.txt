lecosim_add_python_test(solver_bad_input NEEDS lecosimFoam
  SCRIPT check_bad_input.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${PROJECT_SOURCE_DIR}/tests/integration/packed_bed/case ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration foam_solver bad-input)
