lecosim_add_python_test(restart_continue_run NEEDS lecosimFoam
  SCRIPT check_restart.py
  ARGS   ${PROJECT_SOURCE_DIR}/cases/wachem2001/run ${CMAKE_CURRENT_BINARY_DIR}/work
  LABELS integration foam_solver cases)
