openfoam_add_application(lecosimFoam
  SOURCES lecosimFoam.C particleCoupling.C
  LIBS    lecosim::liggghts lecosim::coupler)
