lecosim_add_python_test(foam_channel_poiseuille NEEDS lecosimFoam
  SCRIPT check_channel.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/case ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration foam_solver)
lecosim_add_python_test(bed_monitor_analytic_fields NEEDS lecosimFoam
  SCRIPT check_monitor.py
  ARGS   $<TARGET_FILE:lecosimFoam> ${CMAKE_CURRENT_SOURCE_DIR}/monitor_case ${CMAKE_CURRENT_BINARY_DIR}/monitor
  LABELS integration foam_solver parallel)

# sparseCholesky's factorisations belong to their mesh: two meshes in one process, alternating
if(TARGET lecosimFoam_sparseCholesky)
  openfoam_add_application(sparseCholeskyTwoMeshes
    SOURCES sparseCholeskyTwoMeshes.C
    LIBS    lecosimFoam_sparseCholesky)
  set_target_properties(sparseCholeskyTwoMeshes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME sparseCholesky_two_meshes
    COMMAND ${CMAKE_COMMAND} -E env WM_PROJECT_DIR=/usr/share/openfoam FOAM_ETC=/usr/share/openfoam/etc WM_PROJECT=OpenFOAM
            sh -c "rm -rf case && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/two_meshes_case' case && cd case && blockMesh -region A > log.blockMesh.A && blockMesh -region B > log.blockMesh.B && '$<TARGET_FILE:sparseCholeskyTwoMeshes>'"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(sparseCholesky_two_meshes PROPERTIES LABELS "integration;foam_solver" TIMEOUT 120)
else()
  lecosim_skip_test(sparseCholesky_two_meshes "needs lecosimFoam's sparseCholesky, not built (LECOSIM_WITH_OPENFOAM=OFF)"
                    LABELS integration foam_solver)
endif()
