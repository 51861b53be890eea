openfoam_add_application(lecosimFoam
  SOURCES lecosimFoam.C particleCoupling.C bedMonitor.C sparseCholesky.C
  LIBS    lecosim::liggghts lecosim::coupler)
