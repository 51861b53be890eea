lecosim_add_python_test(packed_bed_pressure_drop NEEDS lecosimFoam TIMEOUT 900
  SCRIPT check_packed_bed.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration foam_solver)
lecosim_add_python_test(packed_bed_3d_pressure_drop NEEDS lecosimFoam
  SCRIPT check_packed_bed_3d.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case3d ${CMAKE_CURRENT_BINARY_DIR}/3d
  LABELS integration foam_solver parallel)
