lecosim_add_python_test(packing_hardsphere_vs_hertz NEEDS lecosim-liggghts
  SCRIPT check_packing.py
  ARGS   $<TARGET_FILE:lecosim-liggghts> ${PROJECT_SOURCE_DIR}/cases/packing ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration liggghts_fix)
