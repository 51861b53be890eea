# The hard-sphere fix on every rank of a coupled run (issue 18): the paper's settled bed on two ranks
# (fix hardsphere/louge parallel ghosts) and serially, 0.01 s: every particle once, the bed's momentum
# balance, the cross-boundary mismatches counted.
lecosim_add_python_test(parallel_hardsphere_coupled NEEDS lecosimFoam
  SCRIPT check_parallel_hardsphere_coupled.py
  ARGS   ${PROJECT_SOURCE_DIR}/cases/wachem2001/run ${CMAKE_CURRENT_BINARY_DIR}/work
  LABELS integration foam_solver cases parallel
  TIMEOUT 300)
