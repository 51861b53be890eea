# Unit tests of the collision engine (liggghts_fix/collision); no LIGGGHTS needed.
lecosim_add_gtest(test_collision_louge SOURCES test_louge.cpp LIBS lecosim_collision LABELS unit)
# the engine's event calendar alone (an internal header of liggghts_fix/collision/src) against std::set
lecosim_add_gtest(test_collision_event_calendar SOURCES test_event_calendar.cpp LABELS unit)
target_include_directories(test_collision_event_calendar PRIVATE ${PROJECT_SOURCE_DIR}/liggghts_fix/collision/src)
lecosim_add_gtest(test_collision_engine SOURCES test_engine.cpp LIBS lecosim_collision LABELS unit)
# storage-order independence: ties broken by id, the spatial sort and the caller's reordering change no bit
lecosim_add_gtest(test_collision_order SOURCES test_order.cpp LIBS lecosim_collision LABELS unit)
# the per-particle history and GlobalHistory: an engine rebuilt from them continues bit for bit
lecosim_add_gtest(test_collision_history SOURCES test_history.cpp LIBS lecosim_collision LABELS unit)
# sleeping across steps: at rest without cost, woken by impacts, force changes and lost supports
lecosim_add_gtest(test_collision_sleeping SOURCES test_sleeping.cpp LIBS lecosim_collision LABELS unit)
# the resting-contact rule asks the force: pressed onto the body it rests, else it collides
lecosim_add_gtest(test_collision_resting_contact SOURCES test_resting_contact.cpp LIBS lecosim_collision LABELS unit)
# the parallel fix's record of own-ghost collisions and the comparison of two processes' records
lecosim_add_gtest(test_collision_ghost_collisions SOURCES test_ghost_collisions.cpp LIBS lecosim_collision LABELS unit)
lecosim_add_gtest(test_collision_bad_input SOURCES test_bad_input.cpp LIBS lecosim_collision LABELS "unit;bad-input")
lecosim_add_gtest(test_collision_stress SOURCES test_stress.cpp LIBS lecosim_collision LABELS "unit;stress")

# fix hardsphere/louge in LIGGGHTS (the drop-in executable): physics against analytic values,
# LIGGGHTS' own Hertz contact as a native baseline, and bad input that must fail naming the keyword.
if(TARGET lecosim-liggghts)
  set(_dir ${CMAKE_CURRENT_SOURCE_DIR}/liggghts)
  set(_run ${CMAKE_CURRENT_BINARY_DIR}/liggghts_run)
  file(MAKE_DIRECTORY ${_run})
  function(_hs_test name regex labels)
    add_test(NAME fix_hardsphere_louge.${name}
             COMMAND $<TARGET_FILE:lecosim-liggghts> -var src ${_dir} -log none -in ${_dir}/in.${name}
             WORKING_DIRECTORY ${_run})
    set_tests_properties(fix_hardsphere_louge.${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "${regex}" LABELS "${labels}" TIMEOUT 120)
  endfunction()
  foreach(t headon headon3d headon_hertz oblique_wall periodic settle)
    _hs_test(${t} "CHECK 1" integration)
  endforeach()
  _hs_test(resting_bed "CHECK 1" "integration;stress")
  # oblique-impact sweep on a wall (cases/impacts): the fix on the analytic curve to round-off,
  # LIGGGHTS' Hertz contact with tangential history as the native baseline (loose)
  foreach(t oblique_sweep_hs oblique_sweep_hertz)
    add_test(NAME fix_hardsphere_louge.${t}
             COMMAND $<TARGET_FILE:lecosim-liggghts> -var src ${PROJECT_SOURCE_DIR}/cases/impacts -log none
                     -in ${PROJECT_SOURCE_DIR}/cases/impacts/in.${t}
             WORKING_DIRECTORY ${_run})
    set_tests_properties(fix_hardsphere_louge.${t} PROPERTIES
      PASS_REGULAR_EXPRESSION "CHECK 1" LABELS integration TIMEOUT 120)
  endforeach()
  _hs_test(bad_e "Fix hardsphere/louge e = 1.5 \\[-\\]: must lie in \\[0, 1\\]" bad-input)
  _hs_test(bad_mu "Fix hardsphere/louge mu = -0.3 \\[-\\]: must lie in \\[0, inf\\)" bad-input)
  _hs_test(bad_xi "Fix hardsphere/louge wall_xi = 2 \\[-\\]: must lie in \\[-1, 1\\]" bad-input)
  _hs_test(bad_tc "Fix hardsphere/louge tc = -1 \\[s; 0 disables the TC model\\]: must lie in \\[0, inf\\)" bad-input)
  _hs_test(bad_rest_velocity "Fix hardsphere/louge rest_velocity = -0.01 \\[m/s; 0 disables the resting-contact rule\\]: must lie in \\[0, inf\\)" bad-input)
  _hs_test(bad_sleep "Fix hardsphere/louge sleep = maybe is invalid: must be yes or no" bad-input)
  _hs_test(bad_nonfinite "Fix hardsphere/louge: atom ID 2: particle 1 has a non-finite velocity \\(inf, " bad-input)
  _hs_test(group_outside "Fix hardsphere/louge: 1 atom\\(s\\) are outside group pair: the fix does not see them" integration)
  _hs_test(bad_keyword "Fix hardsphere/louge: unknown keyword foo; valid keywords are e, mu, xi" bad-input)
  _hs_test(bad_value "Fix hardsphere/louge e = abc is invalid: must be a number" bad-input)
  _hs_test(missing_value "Fix hardsphere/louge keyword xi needs 1 value" bad-input)
  _hs_test(bad_integrator "atoms of group all are also integrated by fix integr \\(nve/sphere\\)" bad-input)
  _hs_test(bad_overlap "atom IDs 1 and 2: particles 0 and 1 overlap" bad-input)
  if(MPIEXEC_EXECUTABLE)
    add_test(NAME fix_hardsphere_louge.serial_only
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:lecosim-liggghts>
                     -var src ${_dir} -log none -in ${_dir}/in.serial_only
             WORKING_DIRECTORY ${_run})
    set_tests_properties(fix_hardsphere_louge.serial_only PROPERTIES
      PASS_REGULAR_EXPRESSION "Fix hardsphere/louge runs on one MPI process only \\(this run has 2\\)"
      LABELS bad-input TIMEOUT 120
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
    # parallel ghosts on 2 and 3 processes: the periodic 2D test's exact checks
    foreach(np 2 3)
      add_test(NAME fix_hardsphere_louge.periodic_np${np}
               COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:lecosim-liggghts>
                       -var src ${_dir} -var par ghosts -log none -in ${_dir}/in.periodic
               WORKING_DIRECTORY ${_run})
      set_tests_properties(fix_hardsphere_louge.periodic_np${np} PROPERTIES
        PASS_REGULAR_EXPRESSION "CHECK 1" LABELS "integration;parallel" TIMEOUT 120
        ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
    endforeach()
    # parallel ghosts (docs/parallel_collisions.md): what the ghosts must hold, checked
    foreach(t parallel_cutoff parallel_delay)
      add_test(NAME fix_hardsphere_louge.${t}
               COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:lecosim-liggghts>
                       -var src ${_dir} -log none -in ${_dir}/in.${t}
               WORKING_DIRECTORY ${_run})
      set_tests_properties(fix_hardsphere_louge.${t} PROPERTIES LABELS bad-input TIMEOUT 120
        ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
    endforeach()
    set_tests_properties(fix_hardsphere_louge.parallel_cutoff PROPERTIES PASS_REGULAR_EXPRESSION
      "Fix hardsphere/louge parallel ghosts: the ghost cutoff [0-9.e-]+ m is shorter than 2 r_max \\+ skin \\+ 2 v_max dt = .* set communicate single cutoff [0-9.]+")
    set_tests_properties(fix_hardsphere_louge.parallel_delay PROPERTIES PASS_REGULAR_EXPRESSION
      "Fix hardsphere/louge parallel ghosts needs neigh_modify delay 0 every 1 check yes \\(this run has delay 10 every 1 check yes\\)")
  else()
    lecosim_skip_test(fix_hardsphere_louge.serial_only "needs mpiexec (MPIEXEC_EXECUTABLE not found)" LABELS bad-input)
    lecosim_skip_test(fix_hardsphere_louge.periodic_np2 "needs mpiexec (MPIEXEC_EXECUTABLE not found)" LABELS integration parallel)
    lecosim_skip_test(fix_hardsphere_louge.periodic_np3 "needs mpiexec (MPIEXEC_EXECUTABLE not found)" LABELS integration parallel)
    lecosim_skip_test(fix_hardsphere_louge.parallel_cutoff "needs mpiexec (MPIEXEC_EXECUTABLE not found)" LABELS bad-input)
    lecosim_skip_test(fix_hardsphere_louge.parallel_delay "needs mpiexec (MPIEXEC_EXECUTABLE not found)" LABELS bad-input)
  endif()
else()
  lecosim_skip_test(fix_hardsphere_louge "the fix_hardsphere_louge.* tests need the drop-in executable lecosim-liggghts (LECOSIM_WITH_LIGGGHTS=OFF)"
                    LABELS integration stress bad-input)
endif()
