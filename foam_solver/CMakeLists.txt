# foam_solver: the OpenFOAM v1912 application for the volume-averaged gas.
add_subdirectory(lecosimFoam)
