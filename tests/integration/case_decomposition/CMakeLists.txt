# cases/wachem2001/run --np N: the gas rows cut into the ranks' slabs (--decomposition balanced by the
# initial bed's particles, or equal), written as decomposePar's method manual and accepted by it.
lecosim_add_python_test(case_decomposition NEEDS lecosim-bed-count
  SCRIPT check_case_decomposition.py
  ARGS   ${PROJECT_SOURCE_DIR}/cases/wachem2001 ${CMAKE_CURRENT_BINARY_DIR}/work
  LABELS integration cases parallel
  TIMEOUT 120)
