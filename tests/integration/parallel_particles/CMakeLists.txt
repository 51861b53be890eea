# Particles on every rank (issue 18): the settled bed with Hertz on one rank, two and three, LIGGGHTS in
# the gas's slabs, against each other; a decomposition the coupling cannot follow refused.
lecosim_add_python_test(parallel_particles_hertz NEEDS lecosimFoam
  SCRIPT check_parallel_particles.py
  ARGS   ${PROJECT_SOURCE_DIR}/cases/wachem2001/run ${CMAKE_CURRENT_BINARY_DIR}/work
  LABELS integration foam_solver cases parallel
  TIMEOUT 300)
