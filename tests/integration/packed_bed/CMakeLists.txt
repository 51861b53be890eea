lecosim_add_python_test(packed_bed_pressure_drop NEEDS lecosimFoam TIMEOUT 900
  SCRIPT check_packed_bed.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration foam_solver)
lecosim_add_python_test(packed_bed_3d_pressure_drop NEEDS lecosimFoam
  SCRIPT check_packed_bed_3d.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case3d ${CMAKE_CURRENT_BINARY_DIR}/3d
  LABELS integration foam_solver parallel)
lecosim_add_python_test(packed_bed_resting_lift_off NEEDS lecosimFoam
  SCRIPT check_resting_bed.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/resting_case ${CMAKE_CURRENT_BINARY_DIR}/resting
  LABELS integration foam_solver)
