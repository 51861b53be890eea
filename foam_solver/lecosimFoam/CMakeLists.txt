# lecosimFoam: the solver (lecosimFoam.C and its .H steps), the coupling adapter in its parts,
# the bedMonitor function object and the sparseCholesky pressure solver.
# sparseCholesky is an object library so that tests can link the same solver
# (tests/integration/foam_channel: two meshes, one factorisation each).
add_library(lecosimFoam_sparseCholesky OBJECT sparseCholesky.C)
target_include_directories(lecosimFoam_sparseCholesky PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lecosimFoam_sparseCholesky PUBLIC OpenFOAM::finiteVolume Eigen3::Eigen)

openfoam_add_application(lecosimFoam
  SOURCES lecosimFoam.C
          dictionaryKeys.C couplingSettings.C liggghtsHost.C uniformGridMap.C
          particleCoupling.C particleSummary.C solverClocks.C
          bedMonitor.C bedMeasurements.C
          $<TARGET_OBJECTS:lecosimFoam_sparseCholesky>
  LIBS    lecosim::liggghts lecosim::coupler)
