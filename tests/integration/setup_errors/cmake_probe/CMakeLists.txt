# Configures nothing but FindOpenFOAM, to check its messages on a broken environment.
cmake_minimum_required(VERSION 3.18)
project(openfoam_probe NONE)
list(APPEND CMAKE_MODULE_PATH ${LECOSIM_CMAKE_DIR})
find_package(OpenFOAM REQUIRED)
