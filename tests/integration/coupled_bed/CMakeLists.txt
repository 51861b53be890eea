lecosim_add_python_test(coupled_bed_smallest_run NEEDS lecosimFoam
  SCRIPT check_coupled.py
  ARGS   ${PROJECT_SOURCE_DIR}/cases/wachem2001/run ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration foam_solver cases)
