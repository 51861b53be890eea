lecosim_add_gtest(test_liggghts_session NEEDS lecosim_liggghts
  SOURCES test_liggghts_session.cpp
  LIBS    lecosim::liggghts
  LABELS  integration liggghts_fix)
# The session's subdomains as slabs along y (the gas's cuts) on 2 and 3 ranks: particles in their
# slabs, migrating across the cuts, none lost; another processor grid refused.
if(TARGET lecosim_liggghts AND MPIEXEC_EXECUTABLE)
  add_executable(test_session_slabs test_session_slabs.cpp)
  target_link_libraries(test_session_slabs PRIVATE lecosim::liggghts)
  foreach(_ranks 2 3)
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/slabs${_ranks})
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME liggghts_session_slabs_np${_ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${_ranks} --mca mpi_yield_when_idle 1
                     $<TARGET_FILE:test_session_slabs> ${_work})
    set_tests_properties(liggghts_session_slabs_np${_ranks} PROPERTIES
      LABELS "integration;liggghts_fix;parallel" TIMEOUT 300
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
else()
  lecosim_skip_test(liggghts_session_slabs "needs lecosim_liggghts and mpiexec" LABELS integration liggghts_fix parallel)
endif()
