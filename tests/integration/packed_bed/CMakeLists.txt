lecosim_add_python_test(packed_bed_pressure_drop NEEDS lecosimFoam TIMEOUT 900
  SCRIPT check_packed_bed.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration foam_solver)
