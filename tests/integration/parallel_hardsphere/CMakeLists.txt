# fix hardsphere/louge on 2 and 3 MPI processes (parallel ghosts: the first stage of
# docs/parallel_collisions.md) against the serial fix, LIGGGHTS alone.
# Elastic frictionless spheres in a periodic box: the energy and momentum drift equal what the
# cross-boundary collisions' mismatches explain (the scheme's error, measured and printed).
lecosim_add_python_test(parallel_hardsphere_elastic NEEDS lecosim-liggghts
  SCRIPT check_parallel_hardsphere.py
  ARGS   elastic $<TARGET_FILE:lecosim-liggghts> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
  LABELS integration parallel
  TIMEOUT 300)
# Homogeneous cooling (e = 0.9): Haff's law on 2 and 3 ranks within the serial seeds' scatter, and
# the serial runs against Enskog-Haff theory.
lecosim_add_python_test(parallel_hardsphere_haff NEEDS lecosim-liggghts
  SCRIPT check_parallel_hardsphere.py
  ARGS   haff $<TARGET_FILE:lecosim-liggghts> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
  LABELS integration parallel
  TIMEOUT 300)
# Fast particles in a closed box across subdomains: none lost, none duplicated, none escaped.
lecosim_add_python_test(parallel_hardsphere_closed_box NEEDS lecosim-liggghts
  SCRIPT check_parallel_hardsphere.py
  ARGS   closed_box $<TARGET_FILE:lecosim-liggghts> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
  LABELS integration parallel
  TIMEOUT 300)
